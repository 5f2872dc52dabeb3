#include "bayes_imitation/core/features/config_side_feature_model.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "bayes_imitation/core/features/anchored_wall_odometry.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/wall_compass.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/localisation/place_mapper.h"

namespace bayes_imitation {
namespace {

using CS = ConfigSideFeatureModel;
constexpr int kH = CS::kHeadings;
const char* const kHeadingNames[kH] = {"+x", "+y", "-x", "-y"};

// clamp(floor((v + 6500) / 1000), 0, 12), clamped as a double so that huge
// values never overflow the int.
int SquareOf(double v_mm) {
  const double square = std::floor((v_mm + CS::kOffsetMm) / CS::kSquareMm);
  return static_cast<int>(std::clamp(square, 0.0, static_cast<double>(CS::kSquares - 1)));
}

// "-1500..-501", the first square "..-5501" and the last "5500..".
std::string SquareText(int square) {
  const int from = square * static_cast<int>(CS::kSquareMm) - static_cast<int>(CS::kOffsetMm);
  const int to = from + static_cast<int>(CS::kSquareMm) - 1;
  if (square == 0) return ".." + std::to_string(to);
  if (square == CS::kSquares - 1) return std::to_string(from) + "..";
  return std::to_string(from) + ".." + std::to_string(to);
}

// Running: one wall frame per run sequence, re-anchored from the place
// filter after a kidnap (AnchoredWallOdometry); its state in the state line.
class WallFrameTracker : public CellTrackerInterface {
 public:
  WallFrameTracker(const CS& model, const CellTable& table, std::shared_ptr<const localisation::PlaceMap> map,
                   uint64_t seed)
      : model_(model),
        taught_(TaughtPoseBins(table)),
        frame_(std::move(map), PlaceFeatureModel::RunFilterOptions(), seed, [this](const Pose2D& w) {
          const std::optional<int> bin = CS::PoseBin(w);
          return taught_.empty() || (bin && taught_[static_cast<size_t>(*bin)]);
        }) {}
  std::optional<int> Update(const Scan& scan, const StepContext& context) override {
    const std::optional<Pose2D> pose = frame_.Update(scan, context);
    const std::optional<int> cell = model_.CellAt(scan, pose);
    near_.clear();
    if (cell) {
      const int side = *cell / CS::kPoseBins;
      for (int bin : CS::NearPoseBins(*pose)) near_.push_back(CS::kPoseBins * side + bin);
    }
    return cell;
  }
  std::vector<int> NearCells() const override { return near_; }
  std::string Describe() const override { return frame_.Describe(); }
  std::optional<PlaceEstimate> Place() const override { return frame_.Place(); }

 private:
  // The pose bins (square x heading of the wall frame) the CPT has samples
  // in, for any scan part: the taught way of a run's frame. Empty when
  // nothing is learned (then every pose is on it).
  static std::vector<bool> TaughtPoseBins(const CellTable& table) {
    std::vector<bool> taught(CS::kPoseBins, false);
    bool any = false;
    for (int cell = 0; cell < table.CellCount(); ++cell) {
      if (table.At(cell).translation_mm_s.n() == 0) continue;
      taught[static_cast<size_t>(cell % CS::kPoseBins)] = true;
      any = true;
    }
    return any ? taught : std::vector<bool>();
  }

  const CS& model_;
  std::vector<bool> taught_;  // before frame_, which reads it
  AnchoredWallOdometry frame_;
  std::vector<int> near_;
};

// Learning: the same frame over the taught steps, in order (teaching has no
// kidnaps: the cells come from WallAlignedOdometry alone), and place's map
// of the taught world beside it.
class WallFrameLearner : public FeatureLearnerInterface {
 public:
  explicit WallFrameLearner(const localisation::PlaceMap& start) : mapper_(start, PlaceFeatureModel::kLaserXMm) {}
  std::optional<int> Cell(const Scan& scan, const StepContext& context) override {
    if (context.odometry) mapper_.Observe(scan, context);
    return model_.CellAt(scan, frame_.Update(scan, context));
  }
  void ObserveTruth(const Pose2D& world_pose) override { mapper_.ObserveTruth(world_pose); }
  std::shared_ptr<const FeatureModelInterface> Learned() const override {
    // A new instance (with a copy of the map) only when the map changed.
    if (!learned_ || learned_version_ != mapper_.version()) {
      learned_ = std::make_shared<CS>(std::make_shared<localisation::PlaceMap>(mapper_.map()));
      learned_version_ = mapper_.version();
    }
    return learned_;
  }

 private:
  CS model_;
  WallAlignedOdometry frame_;
  localisation::PlaceMapper mapper_;
  mutable std::shared_ptr<const FeatureModelInterface> learned_;
  mutable int64_t learned_version_ = -1;
};

}  // namespace

ConfigSideFeatureModel::ConfigSideFeatureModel()
    : heading_(std::make_shared<SideHeadingFeatureModel>()), map_(std::make_shared<localisation::PlaceMap>()) {}

ConfigSideFeatureModel::ConfigSideFeatureModel(std::shared_ptr<const localisation::PlaceMap> map)
    : heading_(std::make_shared<SideHeadingFeatureModel>()), map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("config_side feature model needs a map");
}

std::optional<int> ConfigSideFeatureModel::PoseBin(const Pose2D& pose) {
  if (!std::isfinite(pose.x_mm) || !std::isfinite(pose.y_mm) || !std::isfinite(pose.theta_deg)) {
    return std::nullopt;
  }
  // As config: fmod by a full turn keeps lround in range and the sign.
  const long step = std::lround(std::fmod(pose.theta_deg, 360.0) / (360.0 / kHeadings));
  const int hb = static_cast<int>((step % kHeadings + kHeadings) % kHeadings);
  return kSquares * kHeadings * SquareOf(pose.x_mm) + kHeadings * SquareOf(pose.y_mm) + hb;
}

std::vector<int> ConfigSideFeatureModel::NearPoseBins(const Pose2D& pose) {
  const std::optional<int> own = PoseBin(pose);
  if (!own) return {};
  // Per axis: the square beside towards the nearer edge and the distance to it.
  struct Side {
    int step = 0;  // -1, +1; 0: none
    double mm = 0.0;
  };
  const auto side_of = [](double v_mm) {
    const double u = (v_mm + kOffsetMm) / kSquareMm;
    Side side;
    if (!(u >= 0.0 && u < kSquares)) return side;  // clamped into an edge square
    const double f = u - std::floor(u);
    const int square = static_cast<int>(std::floor(u));
    side.step = f < 0.5 ? -1 : 1;
    side.mm = (f < 0.5 ? f : 1.0 - f) * kSquareMm;
    if (square + side.step < 0 || square + side.step >= kSquares) side.step = 0;
    return side;
  };
  const Side x = side_of(pose.x_mm), y = side_of(pose.y_mm);
  struct Near {
    double mm;
    int order, bin;
  };
  std::vector<Near> near;
  const int bx = kSquares * kHeadings, by = kHeadings;
  if (x.step != 0) near.push_back({x.mm, 0, *own + bx * x.step});
  if (y.step != 0) near.push_back({y.mm, 1, *own + by * y.step});
  if (x.step != 0 && y.step != 0) near.push_back({std::hypot(x.mm, y.mm), 2, *own + bx * x.step + by * y.step});
  std::sort(near.begin(), near.end(),
            [](const Near& a, const Near& b) { return a.mm != b.mm ? a.mm < b.mm : a.order < b.order; });
  std::vector<int> bins;
  for (const Near& n : near) bins.push_back(n.bin);
  return bins;
}

std::optional<int> ConfigSideFeatureModel::CellAt(const Scan& scan, const std::optional<Pose2D>& pose) const {
  if (!pose) return std::nullopt;
  const std::optional<int> bin = PoseBin(*pose);
  if (!bin) return std::nullopt;
  const std::optional<int> side = side_->Cell(scan);
  if (!side) return std::nullopt;
  return kPoseBins * *side + *bin;
}

std::optional<int> ConfigSideFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> ConfigSideFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  if (!context.odometry) return std::nullopt;
  return CellAt(scan, WallAlignedOdometry::Aligned(scan, *context.odometry));
}

std::string ConfigSideFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  const int pose = cell % kPoseBins;
  const int xb = pose / (kSquares * kHeadings), yb = pose / kHeadings % kSquares, hb = pose % kHeadings;
  out << side_->DescribeCell(cell / kPoseBins) << " | wall frame x " << SquareText(xb) << " mm, y "
      << SquareText(yb) << " mm, heading " << kHeadingNames[hb];
  return out.str();
}

std::unique_ptr<CellTrackerInterface> ConfigSideFeatureModel::NewTracker(const CellTable& table) const {
  return NewTracker(table, 0);
}

std::unique_ptr<CellTrackerInterface> ConfigSideFeatureModel::NewTracker(const CellTable& table,
                                                                         uint64_t seed) const {
  // Apart from the policy's own generator, which draws from the same seed
  // (the same constant as place's tracker).
  return std::make_unique<WallFrameTracker>(*this, table, map_, seed ^ 0x9e3779b97f4a7c15ULL);
}

std::unique_ptr<FeatureLearnerInterface> ConfigSideFeatureModel::NewFeatureLearner() const {
  return std::make_unique<WallFrameLearner>(*map_);
}

std::string ConfigSideFeatureModel::LearnedText() const {
  if (map_->nodes.empty() && map_->field.empty()) return "";
  return map_->ToText();
}

std::shared_ptr<const FeatureModelInterface> ConfigSideFeatureModel::WithLearnedText(const std::string& text) const {
  return std::make_shared<ConfigSideFeatureModel>(
      std::make_shared<localisation::PlaceMap>(localisation::PlaceMap::FromText(text)));
}

std::vector<FeatureModelParameter> ConfigSideFeatureModel::Parameters() const {
  using G = WallCompassGeometry;
  using W = WallAlignedOdometry;
  return {{"squares", kSquares},          {"headings", kHeadings},        {"square_mm", kSquareMm},
          {"offset_mm", kOffsetMm},       {"chord_mm", G::kChordMm},
          {"flat_mm", G::kFlatMm},        {"settle_s", W::kSettleS},      {"gain", W::kGain},
          {"gate_deg", W::kGateDeg}};
}

// ---------------------------------------------------------------- the back-off level

std::optional<int> SideHeadingFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::string SideHeadingFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  out << side_->DescribeCell(cell / kH) << " | wall frame heading " << kHeadingNames[cell % kH];
  return out.str();
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(ConfigSideFeatureModel, "config_side", 8,
                                       "side_weighted's cell x a pose bin of the wall-aligned odometry = "
                                       "97344 cells")

}  // namespace bayes_imitation
