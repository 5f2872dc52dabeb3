// scan -> cmd_vel latency of the real imitation_node in run mode: starts a
// private rosmaster and the node binary next to this program, then for each
// iteration publishes one LaserScan and waits for the cmd_vel it causes
// (manual time = publish to receipt, over TCP with TCP_NODELAY as the node's
// subscriptions use). Counters p50_us / p99_us / max_us are the percentiles
// over all iterations. Target: p99 < 1 ms.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <geometry_msgs/Twist.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/welford.h"

namespace {

using Clock = std::chrono::steady_clock;

pid_t Spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) _exit(126);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

void Stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGINT);
  for (int i = 0; i < 300 && waitpid(pid, nullptr, WNOHANG) == 0; ++i) usleep(10000);
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

std::string SiblingPath(const std::string& name) {
  char self[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string dir = n > 0 ? std::string(self, n) : std::string(".");
  dir = dir.substr(0, dir.find_last_of('/'));
  return dir + "/" + name;
}

sensor_msgs::LaserScan FarScan() {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser";
  scan.angle_min = static_cast<float>(-80.0 * M_PI / 180.0);
  scan.angle_increment = static_cast<float>(M_PI / 180.0);
  scan.angle_max = static_cast<float>(80.0 * M_PI / 180.0);
  scan.range_min = 0.02f;
  scan.range_max = 3.995f;
  scan.ranges.assign(161, 3.995f);
  scan.ranges[60] = 0.8f;  // a cell with statistics (see main)
  return scan;
}

// The node's cmd_vel, with the time of its arrival.
class CommandWaiter {
 public:
  void Handle(const geometry_msgs::Twist::ConstPtr&) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++count_;
    received_ = Clock::now();
    changed_.notify_all();
  }
  // Waits for the command after `count` commands; false on timeout.
  bool WaitBeyond(int64_t count, Clock::time_point* received) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!changed_.wait_for(lock, std::chrono::seconds(2), [&] { return count_ > count; })) {
      return false;
    }
    *received = received_;
    return true;
  }
  int64_t count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int64_t count_ = 0;
  Clock::time_point received_;
};

CommandWaiter* g_waiter = nullptr;
ros::Publisher* g_scan_publisher = nullptr;

void ScanToCmdVel(benchmark::State& state, bool with_markers) {
  // A marker subscriber makes the node build and send the rviz view per scan
  // too. Its queue is never serviced (roscpp deserializes lazily), so the
  // markers cost the node, not this program's cmd_vel thread.
  ros::CallbackQueue unserviced;
  ros::NodeHandle nh;
  nh.setCallbackQueue(&unserviced);
  ros::Subscriber markers;
  if (with_markers) {
    const boost::function<void(const visualization_msgs::MarkerArray::ConstPtr&)> ignore =
        [](const visualization_msgs::MarkerArray::ConstPtr&) {};
    markers = nh.subscribe<visualization_msgs::MarkerArray>("imitation/markers", 1, ignore);
    for (int i = 0; i < 500 && markers.getNumPublishers() == 0; ++i) usleep(10000);
    usleep(200000);
  }
  sensor_msgs::LaserScan scan = FarScan();
  std::vector<double> latencies_us;
  latencies_us.reserve(state.max_iterations);
  for (auto _ : state) {
    const int64_t before = g_waiter->count();
    scan.header.stamp = ros::Time::now();
    const Clock::time_point sent = Clock::now();
    g_scan_publisher->publish(scan);
    Clock::time_point received;
    if (!g_waiter->WaitBeyond(before, &received)) {
      state.SkipWithError("no cmd_vel within 2 s");
      break;
    }
    const double seconds = std::chrono::duration<double>(received - sent).count();
    state.SetIterationTime(seconds);
    latencies_us.push_back(1e6 * seconds);
    usleep(2000);  // scans come at 10-40 Hz, not back to back
  }
  if (latencies_us.empty()) return;
  std::sort(latencies_us.begin(), latencies_us.end());
  auto percentile = [&](double p) {
    return latencies_us[std::min(latencies_us.size() - 1,
                                 static_cast<size_t>(p * latencies_us.size()))];
  };
  state.counters["p50_us"] = percentile(0.50);
  state.counters["p99_us"] = percentile(0.99);
  state.counters["max_us"] = latencies_us.back();
}

void BM_ScanToCmdVel(benchmark::State& state) { ScanToCmdVel(state, false); }
void BM_ScanToCmdVelWithMarkers(benchmark::State& state) { ScanToCmdVel(state, true); }
BENCHMARK(BM_ScanToCmdVel)->Iterations(2000)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanToCmdVelWithMarkers)
    ->Iterations(2000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf(
          "usage: imitation_latency_bench [--benchmark_* options]\n"
          "Starts a private rosmaster and the imitation_node next to this program (run mode,\n"
          "a small model in /tmp) and measures scan -> cmd_vel latency: p50_us, p99_us, max_us.\n");
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);

  const int port = 20000 + getpid() % 20000;
  const std::string master_uri = "http://localhost:" + std::to_string(port);
  setenv("ROS_MASTER_URI", master_uri.c_str(), 1);
  const pid_t master = Spawn({"rosmaster", "--core", "-p", std::to_string(port)});

  // r[60] = 800 mm: cones 2 (a, beams 54..79) then 0 (b), D = 6: cell 150 + A(2, 0) = 160.
  bayes_imitation::Model model = bayes_imitation::Model::Named("paper");
  using bayes_imitation::Welford;
  model.table.Mutable(160).translation_mm_s = Welford::FromMoments(100, 300, 2.5e5);
  model.table.Mutable(160).rotation_deg_s = Welford::FromMoments(100, 10, 1e4);
  const std::string model_path =
      "/tmp/imitation_latency_bench_" + std::to_string(getpid()) + ".model";
  bayes_imitation::SaveModel(model_path, model);

  ros::init(argc, argv, "imitation_latency_bench", ros::init_options::NoSigintHandler);
  for (int i = 0; i < 200 && !ros::master::check(); ++i) usleep(50000);
  if (!ros::master::check()) {
    std::fprintf(stderr, "imitation_latency_bench: rosmaster did not start on %s\n",
                 master_uri.c_str());
    Stop(master);
    return 1;
  }
  const std::string node_path = SiblingPath("imitation_node");
  const pid_t node = Spawn({node_path, "__name:=imitation_latency_node", "_mode:=run",
                            "_model:=" + model_path, "_log:=/tmp/imitation_latency_bench.log",
                            "_seed:=1"});
  int exit_code = 0;
  {
    ros::NodeHandle nh;
    ros::AsyncSpinner spinner(1);
    spinner.start();
    CommandWaiter waiter;
    g_waiter = &waiter;
    ros::Publisher scan_publisher = nh.advertise<sensor_msgs::LaserScan>("scan", 10);
    g_scan_publisher = &scan_publisher;
    ros::Subscriber commands = nh.subscribe("cmd_vel", 10, &CommandWaiter::Handle, &waiter,
                                            ros::TransportHints().tcpNoDelay());
    for (int i = 0; i < 1000 && (scan_publisher.getNumSubscribers() == 0 ||
                                 commands.getNumPublishers() == 0);
         ++i) {
      usleep(10000);
    }
    if (scan_publisher.getNumSubscribers() == 0) {
      std::fprintf(stderr, "imitation_latency_bench: %s never subscribed to scan\n",
                   node_path.c_str());
      exit_code = 1;
    } else {
      usleep(300000);  // both directions connected
      benchmark::RunSpecifiedBenchmarks();
    }
    spinner.stop();
  }
  Stop(node);
  ros::shutdown();
  Stop(master);
  std::remove(model_path.c_str());
  return exit_code;
}
