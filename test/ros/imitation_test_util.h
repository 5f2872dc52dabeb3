// Helpers of the imitation_node rostests: start the real node binary as a
// child process (so a test can send it SIGINT and read its exit code and
// output), build scans, wait for messages.
#ifndef BAYES_IMITATION_TEST_ROS_IMITATION_TEST_UTIL_H_
#define BAYES_IMITATION_TEST_ROS_IMITATION_TEST_UTIL_H_

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

namespace bayes_imitation {
namespace testing {

// The node under test, started from its build path with ROS arguments.
class NodeProcess {
 public:
  NodeProcess(const std::string& binary, const std::vector<std::string>& args,
              const std::string& output_path)
      : output_path_(output_path) {
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(binary.c_str()));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
  }
  ~NodeProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  void Signal(int signal_number) { kill(pid_, signal_number); }

  // Waits for the exit; returns the exit code, -1 on timeout, 128 + n if killed by signal n.
  int WaitForExit(double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

  std::string Output() const {
    std::ifstream in(output_path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::string output_path_;
  pid_t pid_ = -1;
  bool exited_ = false;
};

// Polls `condition` (spinning the global queue through the async spinner)
// until it holds or timeout_s passes.
inline bool WaitFor(const std::function<bool()>& condition, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!condition()) {
    if (ros::WallTime::now() > deadline) return false;
    ros::WallDuration(0.001).sleep();
  }
  return true;
}

// A URG-like scan in ROS units: 161 beams, -80..80 deg, everything 3.995 m
// (cell 150 of the paper model), or with beam 80 at 0.25 m (cell 75).
inline sensor_msgs::LaserScan PaperScan(bool obstacle_ahead) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser";
  scan.header.stamp = ros::Time::now();
  scan.angle_min = static_cast<float>(-80.0 * M_PI / 180.0);
  scan.angle_increment = static_cast<float>(M_PI / 180.0);
  scan.angle_max = static_cast<float>(80.0 * M_PI / 180.0);
  scan.range_min = 0.02f;
  scan.range_max = 3.995f;
  scan.ranges.assign(161, 3.995f);
  if (obstacle_ahead) scan.ranges[80] = 0.25f;
  return scan;
}

inline std::string TempPrefix() { return "bayes_imitation_test_" + std::to_string(getpid()) + "_"; }

inline std::string TempPath(const std::string& name) { return "/tmp/" + TempPrefix() + name; }

// Removes every TempPath file of this process (call after the tests ran).
inline void RemoveTempFiles() {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/tmp", error)) {
    if (entry.path().filename().string().rfind(TempPrefix(), 0) == 0) {
      std::filesystem::remove(entry.path(), error);
    }
  }
}

}  // namespace testing
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_ROS_IMITATION_TEST_UTIL_H_
