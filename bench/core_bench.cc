// core_bench: the core's speed targets (issue 3).
//   BM_Features        scan -> cell (paper model)         target >= 10 M scans/s
//   BM_PolicyStep      scan -> cell -> sampled velocities target <= 200 ns
//   BM_ParseAndLearn   100 MB scan log -> model (learn)     target >= 200 k records/s
// The log is generated into /tmp when the program starts and deleted at exit.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/io/scan_log.h"

namespace bayes_imitation {
namespace {

constexpr uint64_t kLogBytes = 100ull << 20;

// Scans that look like a room: a few walls and obstacles at random ranges,
// some far readings, some invalid ones (error codes), so every branch of the
// feature code is taken in a realistic mix.
std::vector<Scan> RandomScans(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> wall(150.0, 3000.0);
  std::uniform_int_distribution<int> noise(-30, 30);
  std::vector<Scan> scans(static_cast<size_t>(count));
  for (Scan& scan : scans) {
    double base = wall(rng);
    for (int i = 0; i < kScanBeams; ++i) {
      if (i % 20 == 0) base = wall(rng);
      const int roll = static_cast<int>(rng() % 100);
      double r = base + noise(rng);
      if (roll < 5) r = 0.0;           // URG error code: invalid
      else if (roll < 20) r = 4000.0;  // nothing in range
      scan.ranges_mm[static_cast<size_t>(i)] = std::round(r);
    }
  }
  return scans;
}

void BM_Features(benchmark::State& state) {
  const PaperFeatureModel model;
  const std::vector<Scan> scans = RandomScans(1024, 1);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.Cell(scans[i]));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Features);

void BM_PolicyStep(benchmark::State& state) {
  auto model = std::make_shared<PaperFeatureModel>();
  const std::vector<Scan> scans = RandomScans(1024, 2);
  // Learn from the same kind of scans so most cells are seen; the rest use
  // the nearest-cell fallback.
  Learner learner(model);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> v(300.0, 50.0), w(0.0, 20.0);
  for (const Scan& scan : RandomScans(20000, 4)) learner.Add(scan, v(rng), w(rng));
  Policy policy(model, learner.table(), PolicyOptions{});
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(policy.Decide(scans[i]));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["cells_seen"] = learner.table().SeenCells();
}
BENCHMARK(BM_PolicyStep);

std::string& LogPath() {
  static std::string path;
  return path;
}

// Writes about kLogBytes of records with ScanLogWriter (the real format).
int64_t GenerateLog(const std::string& path) {
  ScanLogWriter writer(path);
  const std::vector<Scan> scans = RandomScans(4096, 5);
  std::mt19937_64 rng(6);
  std::normal_distribution<double> v(300.0, 50.0), w(0.0, 20.0);
  ScanLogRecord record;
  int64_t count = 0;
  uint64_t bytes = 0;
  while (bytes < kLogBytes) {
    record.scan_id = count;
    record.time_s = 0.1 * static_cast<double>(count);
    record.trans_mm_s = std::round(v(rng) * 100.0) / 100.0;
    record.rot_deg_s = std::round(w(rng) * 100.0) / 100.0;
    record.robot_global = Pose2D{std::round(1000.0 * std::sin(0.01 * count)), 500.0, 90.0};
    record.scan = scans[static_cast<size_t>(count) % scans.size()];
    writer.Write(record);
    ++count;
    if (count % 1024 == 0) bytes = std::filesystem::file_size(path);
  }
  return count;
}

void BM_ParseAndLearn(benchmark::State& state) {
  auto model = std::make_shared<PaperFeatureModel>();
  int64_t records = 0;
  for (auto _ : state) {
    // The path `learn` takes: one teaching session with provenance.
    ScanLogReader reader(LogPath());
    Model learned(model);
    learned.has_provenance = true;
    const ModelInput& input = LearnSession(&reader, &learned);
    benchmark::DoNotOptimize(learned.table.SeenCells());
    records += input.records;
  }
  state.SetItemsProcessed(records);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(std::filesystem::file_size(LogPath())));
}
BENCHMARK(BM_ParseAndLearn)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  LogPath() = (std::filesystem::temp_directory_path() /
               ("core_bench_" + std::to_string(::getpid()) + ".log"))
                  .string();
  int status = 0;
  try {
    const int64_t records = GenerateLog(LogPath());
    std::fprintf(stderr, "core_bench: generated %s: %lld records, %llu bytes\n", LogPath().c_str(),
                 static_cast<long long>(records),
                 static_cast<unsigned long long>(std::filesystem::file_size(LogPath())));
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "core_bench: error: %s\n", e.what());
    status = 1;
  }
  std::error_code ec;
  std::filesystem::remove(LogPath(), ec);
  benchmark::Shutdown();
  return status;
}
