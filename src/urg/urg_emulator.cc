#include "bayes_imitation/urg/urg_emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "bayes_imitation/serial/emulator_control.h"

namespace bayes_imitation {
namespace urg {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

UrgEmulator::UrgEmulator(UrgEmulatorOptions options)
    : options_(std::move(options)), pty_(options_.link_path) {
  if (!options_.scene_mm.empty() && options_.scene_mm.size() != kMaxStep + 1) {
    throw std::invalid_argument("UrgEmulator: scene_mm must hold kMaxStep + 1 ranges");
  }
}

UrgEmulator::~UrgEmulator() { Stop(); }

UrgParameters UrgEmulator::Parameters() {
  UrgParameters p;
  p.model = "URG-04LX(Hokuyo Automatic Co.,Ltd.)";
  p.dmin_mm = 20;
  p.dmax_mm = 5600;
  p.ares = 1024;
  p.amin = 44;
  p.amax = 725;
  p.afrt = 384;
  p.scan_rpm = 600;
  return p;
}

uint32_t UrgEmulator::SceneRangeMm(int step) {
  const UrgParameters p = Parameters();
  if (step < p.amin || step > p.amax) return 0;  // outside the view: error code 0
  if (step >= 250 && step <= 254) return 1;      // black patch: low intensity
  const double angle = StepToAngleRad(p, step);
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  double range = std::numeric_limits<double>::infinity();
  // Distance along the beam to each wall it points towards.
  if (c > 1e-12) range = std::min(range, 2000.0 / c);
  if (c < -1e-12) range = std::min(range, 800.0 / -c);
  if (s > 1e-12) range = std::min(range, 1500.0 / s);
  if (s < -1e-12) range = std::min(range, 1200.0 / -s);
  if (range > p.dmax_mm) return 0;  // nothing in range
  return static_cast<uint32_t>(std::lround(range));
}

bool UrgEmulator::Start(std::string* error) {
  if (thread_.joinable()) return true;
  stop_ = false;
  boot_time_ = Clock::now();
  ResetState();
  if (!OpenDevice(error)) return false;
  thread_ = std::thread([this] { Run(); });
  return true;
}

void UrgEmulator::Stop() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  CloseDevice();
}

std::string UrgEmulator::SlavePath() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slave_path_;
}

bool UrgEmulator::OpenDevice(std::string* error) {
  if (!pty_.Open(error)) return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    slave_path_ = pty_.slave_path();
  }
  ++devices_created_;
  if (options_.on_device) options_.on_device(pty_.slave_path());
  return true;
}

void UrgEmulator::CloseDevice() {
  pty_.Close();
  std::lock_guard<std::mutex> lock(mutex_);
  slave_path_.clear();
}

void UrgEmulator::ResetState() {
  scip2_ = !options_.boot_in_scip1;
  time_adjust_ = false;
  laser_on_ = false;
  streaming_ = false;
  remaining_scans_ = 0;
  scan_index_ = 0;
  input_.clear();
  silent_until_ = Clock::now();
}

bool UrgEmulator::WaitFor(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
  return !stop_;
}

void UrgEmulator::InjectFault(UrgFault fault, double amount) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    faults_.Add(fault, amount);
  }
  wake_.notify_all();
}

bool UrgEmulator::ApplyControlCommand(const std::string& line, std::string* message) {
  const std::optional<serial::FaultCommand> command = serial::ParseFaultCommand(line, message);
  if (!command) return false;
  InjectFault(command->fault, command->amount);
  *message = "injected " + command->word + " " + std::to_string(command->amount);
  return true;
}

uint32_t UrgEmulator::TimestampMs(Clock::time_point now) const {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - boot_time_).count();
  return static_cast<uint32_t>(ms) & 0xFFFFFFu;
}

void UrgEmulator::Send(const std::string& data) {
  // A real serial line drops bytes nobody reads; give a slow reader 200 ms.
  pty_.Write(data, 200);
}

void UrgEmulator::Reply(const std::string& echo, const std::string& status,
                        const std::vector<std::string>& lines) {
  std::string out = echo + "\n" + status + "\n";
  for (const std::string& line : lines) out += line + "\n";
  out += "\n";
  Send(out);
}

std::vector<uint32_t> UrgEmulator::ScanValues(const ScanRequest& request) const {
  std::vector<uint32_t> values;
  const int cluster = std::max(request.cluster, 1);
  std::vector<uint32_t> live;
  if (options_.scene_source) live = options_.scene_source();
  const std::vector<uint32_t>& scene = options_.scene_source ? live : options_.scene_mm;
  for (int first = request.start_step; first <= request.end_step; first += cluster) {
    // A cluster reports its smallest non-error value, else its first error code.
    uint32_t best = 0;
    bool have_valid = false;
    for (int step = first; step < first + cluster && step <= request.end_step; ++step) {
      const uint32_t v =
          scene.size() != kMaxStep + 1
              ? SceneRangeMm(step)
              : scene[static_cast<size_t>(std::min(step, kMaxStep))];
      if (step == first) best = v;
      if (v >= 20 && (!have_valid || v < best)) {
        best = v;
        have_valid = true;
      }
    }
    values.push_back(best);
  }
  return values;
}

void UrgEmulator::HandleCommand(const std::string& command) {
  const UrgParameters p = Parameters();
  if (!scip2_) {
    // SCIP 1.1 knows no SCIP 2.0 command: it answers "E" to each of them.
    if (command == "SCIP2.0") {
      scip2_ = true;
      Reply(command, "0");
    } else {
      Reply(command, "E");
    }
    return;
  }
  const std::string code = command.substr(0, 2);
  const std::string ok = WithChecksum("00");
  if (time_adjust_) {
    // Time-adjust mode only knows TM1 (read the time) and TM2 (leave).
    if (command == "TM1") {
      Reply(command, ok, {WithChecksum(*EncodeValue(TimestampMs(Clock::now()), 4))});
    } else if (command == "TM2") {
      time_adjust_ = false;
      Reply(command, ok);
    } else {
      Reply(command, WithChecksum("0E"));
    }
    return;
  }
  if (command == "TM0") {
    streaming_ = false;
    time_adjust_ = true;
    Reply(command, ok);
  } else if (command == "SCIP2.0") {
    Reply(command, WithChecksum("0E"));
  } else if (command == "VV") {
    std::vector<std::string> lines = {
        "VEND:Hokuyo Automatic Co.,Ltd.;[", "PROD:SOKUIKI Sensor URG-04LX;[",
        "FIRM:3.1.00(18/Jan./2007);`", "PROT:SCIP 2.0;N"};
    if (options_.vv_quirks) {
      lines.push_back("SERI:H0614967;X");  // wrong checksum, as on some units
      lines.push_back("H0614967");         // and an extra line
    } else {
      lines.push_back("SERI:H0614967;V");
    }
    Reply(command, ok, lines);
  } else if (command == "PP") {
    auto kv = [](const std::string& payload) {
      return payload + ";" + std::string(1, ScipChecksum(payload));
    };
    Reply(command, ok,
          {kv("MODL:" + p.model), kv("DMIN:" + std::to_string(p.dmin_mm)),
           kv("DMAX:" + std::to_string(p.dmax_mm)), kv("ARES:" + std::to_string(p.ares)),
           kv("AMIN:" + std::to_string(p.amin)), kv("AMAX:" + std::to_string(p.amax)),
           kv("AFRT:" + std::to_string(p.afrt)), kv("SCAN:" + std::to_string(p.scan_rpm))});
  } else if (command == "II") {
    auto kv = [](const std::string& payload) {
      return payload + ";" + std::string(1, ScipChecksum(payload));
    };
    Reply(command, ok,
          {kv("MODL:" + p.model), kv(std::string("LASR:") + (laser_on_ ? "ON" : "OFF")),
           kv(std::string("MESM:") + (streaming_ ? "Measuring by Sensitive Mode" : "IDLE")),
           kv("STAT:Sensor works well.")});
  } else if (command == "BM") {
    Reply(command, WithChecksum(laser_on_ ? "02" : "00"));
    laser_on_ = true;
  } else if (command == "QT") {
    streaming_ = false;
    laser_on_ = false;
    Reply(command, ok);
  } else if (command == "RS") {
    streaming_ = false;
    laser_on_ = false;
    boot_time_ = Clock::now();
    Reply(command, ok);
  } else if (code == "SS") {
    Reply(command, ok);  // bit rate changes are no-ops on a USB / pseudo-terminal line
  } else if (code == "MD" || code == "MS" || code == "GD" || code == "GS") {
    ScanRequest request;
    const std::string status = ParseScanCommand(command, kMaxStep, &request);
    if (status != "00") {
      Reply(command, WithChecksum(status));
      return;
    }
    if (request.continuous) {
      Reply(command, ok);
      laser_on_ = true;
      streaming_ = true;
      stream_request_ = request;
      stream_command_ = command;
      remaining_scans_ = request.scan_count;
      scan_index_ = 0;
      next_scan_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options_.scan_period_s));
    } else if (!laser_on_) {
      Reply(command, WithChecksum("10"));
    } else {
      Reply(command, ok,
            EncodeScanLines(TimestampMs(Clock::now()), ScanValues(request),
                            request.chars_per_value));
    }
  } else {
    Reply(command, WithChecksum("0E"));
  }
}

void UrgEmulator::SendScan(Clock::time_point now) {
  const int64_t index = scan_index_++;
  if (index % (stream_request_.skip + 1) != 0) return;
  std::string echo = stream_command_;
  if (stream_request_.scan_count > 0) {
    --remaining_scans_;
    char count[12];
    std::snprintf(count, sizeof(count), "%02d", std::clamp(remaining_scans_, 0, 99));
    echo.replace(13, 2, count);
    if (remaining_scans_ <= 0) streaming_ = false;
  }
  std::vector<std::string> lines =
      EncodeScanLines(TimestampMs(now), ScanValues(stream_request_), stream_request_.chars_per_value);
  int garbage = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const size_t middle = lines.size() / 2 + 1 < lines.size() ? lines.size() / 2 + 1 : 0;
    const std::optional<UrgFault> fault = faults_.TakePacketFault();
    if (fault == UrgFault::kBadChecksum) {
      char& sum = lines[middle].back();
      sum = sum == '0' ? '1' : static_cast<char>(sum - 1);
    } else if (fault == UrgFault::kTruncated) {
      lines[middle].resize(lines[middle].size() / 2);
    }
    garbage = faults_.TakeGarbage();
  }
  std::string out;
  for (int i = 0; i < garbage; ++i) out += "\x01\x7f#garbage~{|}\n";
  if (garbage > 0) out += "\n";
  out += echo + "\n" + WithChecksum("99") + "\n";
  for (const std::string& line : lines) out += line + "\n";
  out += "\n";
  Send(out);
  ++scans_sent_;
}

void UrgEmulator::Run() {
  while (!stop_) {
    double disconnect_s = 0.0;
    double silence_s = 0.0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      faults_.TakeOutages(&disconnect_s, &silence_s);
    }
    if (disconnect_s > 0.0) {
      CloseDevice();
      if (!WaitFor(disconnect_s)) return;
      std::string error;
      while (!OpenDevice(&error)) {
        std::fprintf(stderr, "urg_emulator: %s\n", error.c_str());
        if (!WaitFor(0.5)) return;
      }
      boot_time_ = Clock::now();
      ResetState();
      continue;
    }
    const auto now = Clock::now();
    if (silence_s > 0.0) {
      silent_until_ = now + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(silence_s));
    }
    const bool silent = now < silent_until_;
    int timeout_ms = 20;
    if (streaming_ && !silent) {
      const auto until = std::chrono::duration_cast<std::chrono::milliseconds>(next_scan_ - now);
      timeout_ms = static_cast<int>(std::clamp<long long>(until.count(), 0, 20));
    }
    pollfd pfd{pty_.master_fd(), POLLIN, 0};
    const int ready = ::poll(&pfd, 1, timeout_ms);
    if (ready > 0 && (pfd.revents & POLLIN)) {
      char chunk[512];
      const ssize_t n = ::read(pty_.master_fd(), chunk, sizeof(chunk));
      if (n > 0 && !silent) input_.append(chunk, static_cast<size_t>(n));
    }
    if (silent) {
      input_.clear();
      continue;
    }
    size_t end;
    while ((end = input_.find_first_of("\r\n")) != std::string::npos) {
      const std::string command = input_.substr(0, end);
      input_.erase(0, end + 1);
      if (!command.empty()) HandleCommand(command);
    }
    if (input_.size() > 1024) input_.clear();  // no LF in sight: drop the noise
    const auto after = Clock::now();
    if (streaming_ && after >= next_scan_) {
      SendScan(after);
      const auto period = std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(options_.scan_period_s));
      next_scan_ += period;
      if (next_scan_ < after) next_scan_ = after + period;  // fell behind: skip, like a motor
    }
  }
}

}  // namespace urg
}  // namespace bayes_imitation
