#include "bayes_imitation/core/localisation/place_map.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace localisation {
namespace {

// Reads the text line by line and names the line in every error.
class LineReader {
 public:
  explicit LineReader(const std::string& text) : in_(text) {}
  std::istringstream Next(const std::string& what) {
    std::string line;
    if (!std::getline(in_, line)) {
      throw std::invalid_argument("place map line " + std::to_string(line_ + 1) + ": missing " + what);
    }
    ++line_;
    return std::istringstream(line);
  }
  [[noreturn]] void Fail(const std::string& message) const {
    throw std::invalid_argument("place map line " + std::to_string(line_) + ": " + message);
  }
  template <typename T>
  T Read(std::istringstream& in, const std::string& what) {
    T value;
    if (!(in >> value)) Fail("expected " + what);
    return value;
  }
  void Keyword(std::istringstream& in, const std::string& word) {
    std::string got;
    if (!(in >> got) || got != word) Fail("expected '" + word + "', got '" + got + "'");
  }
  int line() const { return line_; }

 private:
  std::istringstream in_;
  int line_ = 0;
};

Pose2D ReadPose(LineReader* reader, std::istringstream& in) {
  Pose2D p;
  p.x_mm = reader->Read<double>(in, "x_mm");
  p.y_mm = reader->Read<double>(in, "y_mm");
  p.theta_deg = reader->Read<double>(in, "theta_deg");
  if (!std::isfinite(p.x_mm) || !std::isfinite(p.y_mm) || !std::isfinite(p.theta_deg)) {
    reader->Fail("non-finite pose");
  }
  return p;
}

std::vector<Pose2D> ReadPoses(LineReader* reader, const std::string& keyword, int max) {
  std::istringstream head = reader->Next(keyword);
  reader->Keyword(head, keyword);
  const int count = reader->Read<int>(head, keyword + " count");
  if (count < 0 || count > max) reader->Fail(keyword + " count must be 0.." + std::to_string(max));
  std::vector<Pose2D> poses;
  for (int k = 0; k < count; ++k) {
    std::istringstream line = reader->Next(keyword + " pose");
    poses.push_back(ReadPose(reader, line));
  }
  return poses;
}

void WritePose(std::ostream& out, const Pose2D& p) { out << p.x_mm << " " << p.y_mm << " " << p.theta_deg; }

}  // namespace

int PlaceMap::NearestNode(const Pose2D& pose) const {
  int best = -1;
  double best_d = 0.0;
  for (size_t k = 0; k < nodes.size(); ++k) {
    const double d = std::hypot(pose.x_mm - nodes[k].x_mm, pose.y_mm - nodes[k].y_mm) +
                     kHeadingWeightMmPerDeg * std::fabs(NormalizeDeg(pose.theta_deg - nodes[k].theta_deg));
    if (best < 0 || d < best_d) {
      best = static_cast<int>(k);
      best_d = d;
    }
  }
  return best;
}

bool PlaceMap::HasNodeNear(const Pose2D& pose) const {
  for (const Pose2D& n : nodes) {
    if (std::hypot(pose.x_mm - n.x_mm, pose.y_mm - n.y_mm) < kNodeSpacingMm &&
        std::fabs(NormalizeDeg(pose.theta_deg - n.theta_deg)) < kNodeHeadingDeg) {
      return true;
    }
  }
  return false;
}

bool PlaceMap::AgainstTaughtWay(const Pose2D& pose) const {
  if (HasNodeNear(pose)) return false;
  for (const Pose2D& n : nodes) {
    if (std::hypot(pose.x_mm - n.x_mm, pose.y_mm - n.y_mm) < kNodeSpacingMm &&
        std::fabs(NormalizeDeg(pose.theta_deg - n.theta_deg)) > kAgainstDeg) {
      return true;
    }
  }
  return false;
}

bool PlaceMap::MaybeAddNode(const Pose2D& pose) {
  if (static_cast<int>(nodes.size()) >= kMaxNodes || HasNodeNear(pose)) return false;
  nodes.push_back(pose);
  return true;
}

std::string PlaceMap::ToText() const {
  std::ostringstream out;
  out << std::setprecision(10);
  const GridGeometry& g = field.geometry();
  const LikelihoodField::Options& o = field.options();
  out << "place_map 1\n";
  out << "grid " << g.resolution_mm << " " << g.origin_x_mm << " " << g.origin_y_mm << " " << g.width << " "
      << g.height << "\n";
  out << "field " << o.max_distance_mm << " " << o.sigma_mm << " " << o.z_rand << "\n";
  const std::vector<int32_t>& cells = field.occupied_cells();
  out << "occupied " << cells.size() << "\n";
  for (size_t k = 0; k < cells.size(); ++k) out << cells[k] << ((k % 20 == 19 || k + 1 == cells.size()) ? "\n" : " ");
  out << "nodes " << nodes.size() << "\n";
  for (const Pose2D& p : nodes) WritePose(out, p), out << "\n";
  out << "starts " << starts.size() << "\n";
  for (const Pose2D& p : starts) WritePose(out, p), out << "\n";
  if (anchor) {
    out << "anchor ";
    WritePose(out, *anchor);
    out << "\n";
  } else {
    out << "anchor none\n";
  }
  return out.str();
}

PlaceMap PlaceMap::FromText(const std::string& text) {
  LineReader reader(text);
  {
    std::istringstream line = reader.Next("header");
    reader.Keyword(line, "place_map");
    if (reader.Read<int>(line, "version") != 1) reader.Fail("unsupported place_map version");
  }
  GridGeometry g;
  {
    std::istringstream line = reader.Next("grid");
    reader.Keyword(line, "grid");
    g.resolution_mm = reader.Read<double>(line, "resolution_mm");
    g.origin_x_mm = reader.Read<double>(line, "origin_x_mm");
    g.origin_y_mm = reader.Read<double>(line, "origin_y_mm");
    g.width = reader.Read<int>(line, "width");
    g.height = reader.Read<int>(line, "height");
  }
  LikelihoodField::Options o;
  {
    std::istringstream line = reader.Next("field");
    reader.Keyword(line, "field");
    o.max_distance_mm = reader.Read<double>(line, "max_distance_mm");
    o.sigma_mm = reader.Read<double>(line, "sigma_mm");
    o.z_rand = reader.Read<double>(line, "z_rand");
  }
  PlaceMap map;
  try {
    map.field = LikelihoodField(g, o);
  } catch (const std::invalid_argument& e) {
    reader.Fail(e.what());
  }
  std::istringstream head = reader.Next("occupied");
  reader.Keyword(head, "occupied");
  const long long count = reader.Read<long long>(head, "occupied count");
  const long long cells = static_cast<long long>(g.width) * g.height;
  if (count < 0 || count > cells) reader.Fail("occupied count must be 0.." + std::to_string(cells));
  long long read = 0;
  while (read < count) {
    std::istringstream line = reader.Next("occupied cells");
    long long cell;
    while (line >> cell) {
      if (cell < 0 || cell >= cells) reader.Fail("occupied cell " + std::to_string(cell) + " outside the grid");
      const double x = g.origin_x_mm + (static_cast<double>(cell % g.width) + 0.5) * g.resolution_mm;
      const double y = g.origin_y_mm + (static_cast<double>(cell / g.width) + 0.5) * g.resolution_mm;
      if (!map.field.AddHit(x, y)) reader.Fail("occupied cell " + std::to_string(cell) + " listed twice");
      ++read;
    }
    if (!line.eof()) reader.Fail("expected a cell index");
  }
  if (read != count) reader.Fail("occupied lists " + std::to_string(read) + " cells, not " + std::to_string(count));
  map.nodes = ReadPoses(&reader, "nodes", kMaxNodes);
  map.starts = ReadPoses(&reader, "starts", kMaxStarts);
  std::istringstream line = reader.Next("anchor");
  reader.Keyword(line, "anchor");
  std::string rest;
  std::getline(line >> std::ws, rest);
  if (rest != "none") {
    std::istringstream pose(rest);
    map.anchor = ReadPose(&reader, pose);
  }
  return map;
}

}  // namespace localisation
}  // namespace bayes_imitation
