#include "bayes_imitation/urg/urg_driver.h"

#include <stdlib.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>

#include "bayes_imitation/core/features/scan_resampling.h"

namespace bayes_imitation {
namespace urg {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr size_t kRateWindow = 10;

double SystemNowS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double ToSeconds(std::chrono::system_clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

// USB-ACM devices and pseudo-terminals ignore the bit rate: no probing.
bool BitRateMatters(const std::string& path) {
  char resolved[PATH_MAX];
  const std::string real = ::realpath(path.c_str(), resolved) ? resolved : path;
  return real.find("ttyACM") == std::string::npos && real.rfind("/dev/pts/", 0) != 0;
}

UrgResult Fail(UrgResult::Code code, std::string message) {
  UrgResult r;
  r.code = code;
  r.message = std::move(message);
  return r;
}

}  // namespace

std::string ValidateOptions(const UrgDriverOptions& o) {
  if (o.serial_port.empty()) return "serial_port is empty";
  if (o.serial_baud != 19200 && o.serial_baud != 38400 && o.serial_baud != 57600 &&
      o.serial_baud != 115200) {
    return "serial_baud " + std::to_string(o.serial_baud) +
           " is not one of 19200, 38400, 57600, 115200";
  }
  if (!std::isfinite(o.angle_min_rad) || !std::isfinite(o.angle_max_rad) ||
      o.angle_min_rad >= o.angle_max_rad) {
    return "angle_min must be smaller than angle_max";
  }
  if (o.cluster < 1 || o.cluster > 99) return "cluster must be in 1..99";
  if (o.skip < 0 || o.skip > 9) return "skip must be in 0..9";
  if (o.error_limit < 0) return "error_limit must be >= 0";
  if (!(o.read_timeout_s > 0)) return "read_timeout must be positive";
  if (!(o.reconnect_initial_s > 0) || o.reconnect_max_s < o.reconnect_initial_s) {
    return "reconnect delays must be positive and initial <= max";
  }
  if (!std::isfinite(o.time_offset_s)) return "time_offset must be finite";
  return "";
}

const char* ToString(UrgDriverState state) {
  switch (state) {
    case UrgDriverState::kStopped: return "stopped";
    case UrgDriverState::kConnecting: return "connecting";
    case UrgDriverState::kStreaming: return "streaming";
    case UrgDriverState::kWaitingToReconnect: return "waiting to reconnect";
  }
  return "?";
}

UrgDriver::UrgDriver(UrgDriverOptions options, ScanCallback on_scan)
    : options_(std::move(options)), on_scan_(std::move(on_scan)) {
  diagnostics_.port = options_.serial_port;
}

UrgDriver::~UrgDriver() { Stop(); }

void UrgDriver::Start() {
  if (thread_.joinable()) return;
  stop_ = false;
  start_s_ = SystemNowS();
  thread_ = std::thread([this] { Run(); });
}

void UrgDriver::Stop() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  SetState(UrgDriverState::kStopped);
}

std::optional<Scan> UrgDriver::LatestScan() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

UrgDiagnostics UrgDriver::Diagnostics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  UrgDiagnostics d = diagnostics_;
  if (recent_scans_.size() >= 2) {
    const double span =
        std::chrono::duration<double>(recent_scans_.back() - recent_scans_.front()).count();
    if (span > 0) d.scan_rate_hz = (recent_scans_.size() - 1) / span;
  }
  if (!recent_scans_.empty()) {
    d.seconds_since_last_scan =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - recent_scans_.back())
            .count();
  }
  return d;
}

void UrgDriver::SetState(UrgDriverState state) {
  std::lock_guard<std::mutex> lock(mutex_);
  diagnostics_.state = state;
}

bool UrgDriver::Wait(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
  return !stop_;
}

void UrgDriver::CountError(const UrgResult& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  diagnostics_.last_error = std::string(ToString(result.code)) + ": " + result.message;
  switch (result.code) {
    case UrgResult::Code::kChecksum: ++diagnostics_.dropped_checksum; break;
    case UrgResult::Code::kMalformed: ++diagnostics_.dropped_malformed; break;
    case UrgResult::Code::kDeviceError: ++diagnostics_.device_errors; break;
    case UrgResult::Code::kTimeout: ++diagnostics_.timeouts; break;
    case UrgResult::Code::kIoError: ++diagnostics_.io_errors; break;
    case UrgResult::Code::kOk: break;
  }
}

void UrgDriver::Run() {
  double backoff = options_.reconnect_initial_s;
  while (!stop_) {
    SetState(UrgDriverState::kConnecting);
    bool streamed = false;
    const UrgResult result = ConnectAndStream(&streamed);
    if (stop_) break;
    CountError(result);
    // A connection that delivered scans was healthy: start the backoff over.
    if (streamed) backoff = options_.reconnect_initial_s;
    SetState(UrgDriverState::kWaitingToReconnect);
    if (!Wait(backoff)) break;
    backoff = std::min(backoff * 2.0, options_.reconnect_max_s);
  }
  SetState(UrgDriverState::kStopped);
}

UrgResult UrgDriver::Connect(UrgSession* session, SerialPort* port) {
  bool switched = false;
  UrgResult r = session->EnterScip2(&switched);
  if (r.code == UrgResult::Code::kTimeout && BitRateMatters(options_.serial_port)) {
    // An RS-232 URG may still run at another bit rate (19200 after power-up):
    // find it, then move the sensor to the configured one.
    for (int baud : {19200, 38400, 57600, 115200}) {
      if (baud == options_.serial_baud || stop_) continue;
      std::string error;
      if (!port->SetBaud(baud, &error)) continue;
      if (!session->EnterScip2(&switched).ok()) continue;
      r = session->SetBitRate(options_.serial_baud);
      if (r.ok() && port->SetBaud(options_.serial_baud, &error)) {
        r = session->EnterScip2(&switched);
      }
      break;
    }
    if (!r.ok()) {
      std::string ignored;
      port->SetBaud(options_.serial_baud, &ignored);
    }
  }
  if (!r.ok()) return r;

  // Repeated VV can hang some URG-04LX units: ask once per driver lifetime.
  VersionInfo version;
  if (!have_version_) {
    r = session->ReadVersion(&version);
    if (!r.ok()) return r;
  }
  UrgParameters params;
  r = session->ReadParameters(&params);
  if (!r.ok()) return r;
  SensorState state;
  r = session->ReadState(&state);
  if (!r.ok()) return r;

  request_ = ScanRequest{};
  request_.continuous = true;
  request_.chars_per_value = 3;
  request_.start_step = AngleRadToStep(params, options_.angle_min_rad);
  request_.end_step = AngleRadToStep(params, options_.angle_max_rad);
  request_.cluster = options_.cluster;
  request_.skip = options_.skip;
  request_.scan_count = 0;
  if (request_.end_step < request_.start_step) {
    return Fail(UrgResult::Code::kDeviceError, "angle_min/angle_max select no step");
  }
  r = session->StartScanning(request_);
  if (!r.ok()) return r;

  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_version_) {
    diagnostics_.version = version;
    have_version_ = true;
  }
  diagnostics_.parameters = params;
  diagnostics_.sensor_state = state;
  diagnostics_.switched_from_scip1 = switched;
  ++diagnostics_.connects;
  diagnostics_.consecutive_errors = 0;
  diagnostics_.state = UrgDriverState::kStreaming;
  return UrgResult::Ok();
}

UrgResult UrgDriver::ConnectAndStream(bool* streamed) {
  std::string error;
  std::unique_ptr<SerialPort> port =
      SerialPort::Open(options_.serial_port, options_.serial_baud, &error);
  if (!port) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++diagnostics_.connect_failures;
    return Fail(UrgResult::Code::kIoError, error);
  }
  UrgSession session(port.get(), options_.read_timeout_s);
  UrgResult r = Connect(&session, port.get());
  if (!r.ok()) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++diagnostics_.connect_failures;
    r.message = "connect: " + r.message;
    return r;
  }
  clock_.Reset();
  int consecutive = 0;
  while (!stop_) {
    RawScan raw;
    r = session.ReadScan(&raw);
    if (r.ok()) {
      consecutive = 0;
      *streamed = true;
      Deliver(raw);
      continue;
    }
    if (r.code == UrgResult::Code::kTimeout || r.code == UrgResult::Code::kIoError) return r;
    // A bad scan is dropped and counted; too many in a row mean a sick link.
    CountError(r);
    ++consecutive;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      diagnostics_.consecutive_errors = consecutive;
    }
    if (consecutive > options_.error_limit) {
      session.LaserOff();
      return Fail(r.code, "more than " + std::to_string(options_.error_limit) +
                              " consecutive bad scans, last: " + r.message);
    }
  }
  session.LaserOff();  // leave the sensor quiet for the next user
  return UrgResult::Ok();
}

void UrgDriver::Deliver(const RawScan& raw) {
  UrgParameters params;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    params = diagnostics_.parameters;
  }
  const int cluster = std::max(request_.cluster, 1);
  const int count = static_cast<int>(raw.values.values_mm.size());
  const double step_rad = 2.0 * kPi / params.ares;
  FullScan full;
  full.sensor_timestamp_ms = raw.values.timestamp_ms;
  full.stamp_s =
      clock_.Update(raw.values.timestamp_ms, ToSeconds(raw.received)) + options_.time_offset_s;
  // A cluster's reading is placed at the middle of its steps.
  const double first_step = request_.start_step + (cluster - 1) / 2.0;
  full.angle_min_rad = StepToAngleRad(params, first_step);
  full.angle_increment_rad = cluster * step_rad;
  full.angle_max_rad = full.angle_min_rad + (count - 1) * full.angle_increment_rad;
  const double turn_s = 60.0 / params.scan_rpm;
  full.time_increment_s = turn_s / params.ares * cluster;
  full.scan_time_s = turn_s * (request_.skip + 1);
  full.range_min_m = params.dmin_mm * 1e-3;
  full.range_max_m = params.dmax_mm * 1e-3;
  full.ranges_mm = raw.values.values_mm;

  LaserGeometry geometry;
  geometry.angle_min_deg = full.angle_min_rad * 180.0 / kPi;
  geometry.angle_increment_deg = full.angle_increment_rad * 180.0 / kPi;
  const std::vector<double> ranges(full.ranges_mm.begin(), full.ranges_mm.end());
  Scan scan = ResampleToPaperBeams(ranges, geometry, full.stamp_s - start_s_);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = scan;
    ++diagnostics_.scans;
    diagnostics_.consecutive_errors = 0;
    recent_scans_.push_back(std::chrono::steady_clock::now());
    while (recent_scans_.size() > kRateWindow) recent_scans_.pop_front();
  }
  if (on_scan_) on_scan_(full);
}

}  // namespace urg
}  // namespace bayes_imitation
