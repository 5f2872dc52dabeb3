#include "bayes_imitation/arcos/arcos_driver.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "bayes_imitation/serial/serial_port.h"

namespace bayes_imitation {
namespace arcos {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
constexpr int kSyncRounds = 5;  // full SYNC0..2 rounds before giving up (ARIA tries ~10 packets)

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double SystemNowS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

int Round(double v) { return static_cast<int>(std::lround(v)); }

}  // namespace

ArcosDriverOptions WithRobotLimits(ArcosDriverOptions o, const RobotParams& robot) {
  o.max_vel_mm_s = robot.max_trans_mm_s;
  o.max_rot_vel_deg_s = robot.max_rot_deg_s;
  o.trans_accel_mm_s2 = robot.trans_accel_mm_s2;
  o.trans_decel_mm_s2 = robot.trans_decel_mm_s2;
  o.rot_accel_deg_s2 = robot.rot_accel_deg_s2;
  o.rot_decel_deg_s2 = robot.rot_decel_deg_s2;
  return o;
}

std::string ValidateOptions(const ArcosDriverOptions& o) {
  if (o.port.empty()) return "port is empty";
  const int bauds[] = {9600, 19200, 38400, 57600, 115200};
  if (std::find(std::begin(bauds), std::end(bauds), o.baud) == std::end(bauds)) {
    return "baud " + std::to_string(o.baud) + " is not one of 9600, 19200, 38400, 57600, 115200";
  }
  if (!(o.command_timeout_s > 0) || !std::isfinite(o.command_timeout_s)) {
    return "cmd_vel_timeout must be a positive number of seconds";
  }
  if (!(o.pulse_period_s > 0) || o.pulse_period_s > 1.0) {
    return "pulse period must be in (0, 1] s (ARCOS needs a packet every second)";
  }
  if (!(o.resend_period_s > 0)) return "resend period must be positive";
  if (!(o.sip_timeout_s > 0)) return "sip timeout must be positive";
  if (!(o.sync_timeout_s > 0)) return "sync timeout must be positive";
  if (!(o.reconnect_initial_s > 0) || o.reconnect_max_s < o.reconnect_initial_s) {
    return "reconnect delays must be positive and initial <= max";
  }
  for (double v : {o.max_vel_mm_s, o.max_rot_vel_deg_s, o.trans_accel_mm_s2, o.trans_decel_mm_s2,
                   o.rot_accel_deg_s2, o.rot_decel_deg_s2}) {
    if (!(v >= 0) || v > 32767) return "limits must be in [0, 32767]";
  }
  return "";
}

const char* ToString(ArcosDriverState state) {
  switch (state) {
    case ArcosDriverState::kStopped: return "stopped";
    case ArcosDriverState::kConnecting: return "connecting";
    case ArcosDriverState::kConnected: return "connected";
    case ArcosDriverState::kWaitingToReconnect: return "waiting to reconnect";
  }
  return "?";
}

ArcosDriver::ArcosDriver(ArcosDriverOptions options, ArcosParams params, SipCallback on_sip)
    : options_(std::move(options)),
      params_(std::move(params)),
      on_sip_(std::move(on_sip)),
      odometry_(params_) {
  status_.port = options_.port;
  want_motors_ = options_.enable_motors;
  if (::pipe2(wake_pipe_, O_NONBLOCK | O_CLOEXEC) != 0) wake_pipe_[0] = wake_pipe_[1] = -1;
}

ArcosDriver::~ArcosDriver() {
  Stop();
  if (wake_pipe_[0] >= 0) ::close(wake_pipe_[0]);
  if (wake_pipe_[1] >= 0) ::close(wake_pipe_[1]);
}

void ArcosDriver::Start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { Run(); });
}

void ArcosDriver::Stop() {
  stop_ = true;
  Wake();
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  SetState(ArcosDriverState::kStopped);
}

void ArcosDriver::Wake() {
  if (wake_pipe_[1] < 0) return;
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_pipe_[1], &byte, 1);  // full pipe: already awake
}

void ArcosDriver::SetVel(double mm_per_s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    want_vel_ = std::isfinite(mm_per_s) ? mm_per_s : 0.0;
    command_time_ = Clock::now();
    have_command_ = true;
  }
  Wake();
}

void ArcosDriver::SetRotVel(double deg_per_s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    want_rot_ = std::isfinite(deg_per_s) ? deg_per_s : 0.0;
    command_time_ = Clock::now();
    have_command_ = true;
  }
  Wake();
}

void ArcosDriver::SetVelocities(double mm_per_s, double deg_per_s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    want_vel_ = std::isfinite(mm_per_s) ? mm_per_s : 0.0;
    want_rot_ = std::isfinite(deg_per_s) ? deg_per_s : 0.0;
    command_time_ = Clock::now();
    have_command_ = true;
  }
  Wake();
}

double ArcosDriver::GetVel() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.vel_mm_s;
}

double ArcosDriver::GetRotVel() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.rot_vel_deg_s;
}

Pose2D ArcosDriver::GetPose() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.pose;
}

bool ArcosDriver::IsBumped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.front_bumpers != 0 || status_.rear_bumpers != 0;
}

bool ArcosDriver::IsStalled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.left_stalled || status_.right_stalled;
}

void ArcosDriver::EnableMotors(bool enable) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    want_motors_ = enable;
    motors_request_ = true;
  }
  Wake();
}

void ArcosDriver::ResetOdometry() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seto_request_ = true;
  }
  Wake();
}

ArcosStatus ArcosDriver::Status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ArcosStatus s = status_;
  if (have_sip_) {
    s.seconds_since_last_sip = std::chrono::duration<double>(Clock::now() - last_sip_).count();
  }
  return s;
}

void ArcosDriver::SetState(ArcosDriverState state) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_.state = state;
}

void ArcosDriver::Fail(std::string message, int64_t ArcosStatus::*counter) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_.last_error = std::move(message);
  if (counter) ++(status_.*counter);
}

bool ArcosDriver::Wait(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
  return !stop_;
}

bool ArcosDriver::Send(serial::SerialPort* port, const std::string& packet, std::string* error) {
  if (port->Write(packet, error)) return true;
  Fail(*error, &ArcosStatus::io_errors);
  return false;
}

void ArcosDriver::Run() {
  double backoff = options_.reconnect_initial_s;
  while (!stop_) {
    SetState(ArcosDriverState::kConnecting);
    bool served = false;
    const std::string error = ConnectAndServe(&served);
    if (stop_) break;
    if (!link_was_lost_) {
      link_was_lost_ = true;
      link_lost_ = Clock::now();
    }
    if (!error.empty()) Fail(error, nullptr);
    // A connection that got SIPs was healthy: start the backoff over.
    if (served) backoff = options_.reconnect_initial_s;
    SetState(ArcosDriverState::kWaitingToReconnect);
    // An unplugged device is watched for instead of waited for: when its
    // path (re)appears the next attempt starts at once.
    const bool device_missing = ::access(options_.port.c_str(), F_OK) != 0;
    const auto until = Clock::now() + Seconds(backoff);
    bool stopped = false;
    while (Clock::now() < until) {
      if (!Wait(device_missing ? 0.02 : backoff)) {
        stopped = true;
        break;
      }
      if (device_missing && ::access(options_.port.c_str(), F_OK) == 0) break;
      if (!device_missing) break;
    }
    if (stopped) break;
    backoff = std::min(backoff * 2.0, options_.reconnect_max_s);
  }
  SetState(ArcosDriverState::kStopped);
}

std::string ArcosDriver::ConnectAndServe(bool* served) {
  std::string error;
  std::unique_ptr<serial::SerialPort> port =
      serial::SerialPort::Open(options_.port, options_.baud, &error);
  if (!port) {
    Fail(error, &ArcosStatus::connect_failures);
    return error;
  }
  framer_.Clear();
  error = Sync(port.get());
  if (!error.empty()) {
    Fail(error, &ArcosStatus::connect_failures);
    return error;
  }
  return Serve(port.get(), served);
}

std::string ArcosDriver::Sync(serial::SerialPort* port) {
  std::string error;
  for (int round = 0; round < kSyncRounds && !stop_; ++round) {
    bool round_ok = true;
    for (uint8_t step = cmd::kSync0; step <= cmd::kSync2 && round_ok && !stop_; ++step) {
      if (!Send(port, CommandPacket(step), &error)) return "sync: " + error;
      const auto deadline = Clock::now() + Seconds(options_.sync_timeout_s);
      bool answered = false;
      while (!answered && round_ok && !stop_) {
        std::string bytes, data;
        const serial::ReadStatus st = port->ReadBytes(deadline, &bytes, &error);
        if (st == serial::ReadStatus::kError) {
          Fail(error, &ArcosStatus::io_errors);
          return "sync: " + error;
        }
        const auto now = Clock::now();
        framer_.Feed(bytes, now);
        while (!answered && round_ok && framer_.Next(&data, now)) {
          const uint8_t id = static_cast<uint8_t>(data[0]);
          if (IsStandardSip(id)) {
            // Still open from an earlier client that never sent CLOSE: close
            // it and sync again (ArRobot::asyncConnectHandler does the same).
            {
              std::lock_guard<std::mutex> lock(mutex_);
              ++status_.already_open;
            }
            if (!Send(port, CommandPacket(cmd::kClose), &error)) return "sync: " + error;
            const auto quiet_until = Clock::now() + std::chrono::milliseconds(1000);
            auto last_sip = Clock::now();
            while (Clock::now() < quiet_until &&
                   Clock::now() - last_sip < std::chrono::milliseconds(250)) {
              bytes.clear();
              if (port->ReadBytes(Clock::now() + std::chrono::milliseconds(50), &bytes, &error) ==
                  serial::ReadStatus::kError) {
                return "sync: " + error;
              }
              framer_.Feed(bytes, Clock::now());
              while (framer_.Next(&data, Clock::now())) {
                if (IsStandardSip(static_cast<uint8_t>(data[0]))) {
                  last_sip = Clock::now();
                  Send(port, CommandPacket(cmd::kClose), &error);
                }
              }
            }
            port->DiscardInput();
            framer_.Clear();
            round_ok = false;
          } else if (id == step) {
            if (step == cmd::kSync2) {
              std::string why;
              const auto identity = DecodeSync2Reply(data, &why);
              std::lock_guard<std::mutex> lock(mutex_);
              if (identity) status_.identity = *identity;
            }
            answered = true;
          }
          // Anything else (a late reply of an earlier round) is skipped.
        }
        if (!answered && Clock::now() >= deadline) round_ok = false;
      }
    }
    if (round_ok && !stop_) return "";
  }
  return stop_ ? "" : "sync: no SYNC0/SYNC1/SYNC2 reply from " + options_.port;
}

std::string ArcosDriver::Serve(serial::SerialPort* port, bool* served) {
  std::string error;
  const auto connected_at = Clock::now();
  // OPEN; the motors come up disabled after every OPEN. Zero first: nothing
  // commanded before this connection reaches the motors.
  bool ok = Send(port, CommandPacket(cmd::kOpen), &error) &&
            Send(port, CommandPacket(cmd::kPulse), &error);
  bool motors;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    motors = want_motors_;
    motors_request_ = false;
  }
  ok = ok && Send(port, IntCommandPacket(cmd::kEnable, motors ? 1 : 0), &error);
  if (ok && options_.max_vel_mm_s > 0) ok = Send(port, IntCommandPacket(cmd::kSetV, Round(options_.max_vel_mm_s)), &error);
  if (ok && options_.max_rot_vel_deg_s > 0) ok = Send(port, IntCommandPacket(cmd::kSetRV, Round(options_.max_rot_vel_deg_s)), &error);
  if (ok && options_.trans_accel_mm_s2 > 0) ok = Send(port, IntCommandPacket(cmd::kSetA, Round(options_.trans_accel_mm_s2)), &error);
  if (ok && options_.trans_decel_mm_s2 > 0) ok = Send(port, IntCommandPacket(cmd::kSetA, -Round(options_.trans_decel_mm_s2)), &error);
  if (ok && options_.rot_accel_deg_s2 > 0) ok = Send(port, IntCommandPacket(cmd::kSetRA, Round(options_.rot_accel_deg_s2)), &error);
  if (ok && options_.rot_decel_deg_s2 > 0) ok = Send(port, IntCommandPacket(cmd::kSetRA, -Round(options_.rot_decel_deg_s2)), &error);
  ok = ok && Send(port, IntCommandPacket(cmd::kVel, 0), &error) &&
       Send(port, IntCommandPacket(cmd::kRVel, 0), &error);
  if (!ok) return "open: " + error;
  odometry_.Rebase();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.state = ArcosDriverState::kConnected;
    status_.commanded_vel_mm_s = status_.commanded_rot_vel_deg_s = 0.0;
    status_.motors_enabled = false;  // until this connection's first SIP says otherwise
    ++status_.connects;
  }

  int sent_vel = 0, sent_rot = 0;
  bool was_fresh = false;
  auto last_good_sip = connected_at;
  auto next_pulse = Clock::now() + Seconds(options_.pulse_period_s);
  auto next_resend = Clock::now() + Seconds(options_.resend_period_s);
  while (!stop_) {
    auto now = Clock::now();
    int vel = 0, rot = 0;
    bool send_enable = false, send_seto = false, enable = true;
    Clock::time_point expires = now + std::chrono::hours(1);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool fresh = have_command_ && command_time_ >= connected_at &&
                         now - command_time_ <= Seconds(options_.command_timeout_s);
      if (fresh) {
        double v = want_vel_, w = want_rot_;
        if (options_.max_vel_mm_s > 0) v = std::clamp(v, -options_.max_vel_mm_s, options_.max_vel_mm_s);
        if (options_.max_rot_vel_deg_s > 0) w = std::clamp(w, -options_.max_rot_vel_deg_s, options_.max_rot_vel_deg_s);
        vel = Round(v);
        rot = Round(w);
        expires = command_time_ + Seconds(options_.command_timeout_s);
      } else if (was_fresh) {
        ++status_.watchdog_stops;
      }
      was_fresh = fresh;
      send_enable = motors_request_;
      enable = want_motors_;
      send_seto = seto_request_;
      motors_request_ = seto_request_ = false;
    }
    if (send_enable && !Send(port, IntCommandPacket(cmd::kEnable, enable ? 1 : 0), &error)) return error;
    if (send_seto) {
      if (!Send(port, CommandPacket(cmd::kSetO), &error)) return error;
      odometry_.Reset();
    }
    if (vel != sent_vel || rot != sent_rot || now >= next_resend) {
      if (!Send(port, IntCommandPacket(cmd::kVel, vel), &error) ||
          !Send(port, IntCommandPacket(cmd::kRVel, rot), &error)) {
        return error;
      }
      if (on_sent_) on_sent_(vel, rot);
      sent_vel = vel;
      sent_rot = rot;
      next_resend = now + Seconds(options_.resend_period_s);
      next_pulse = now + Seconds(options_.pulse_period_s);
      std::lock_guard<std::mutex> lock(mutex_);
      status_.commanded_vel_mm_s = vel;
      status_.commanded_rot_vel_deg_s = rot;
    }
    if (now >= next_pulse) {
      if (!Send(port, CommandPacket(cmd::kPulse), &error)) return error;
      next_pulse = now + Seconds(options_.pulse_period_s);
    }
    if (now - last_good_sip > Seconds(options_.sip_timeout_s)) {
      Fail("no SIP for " + std::to_string(options_.sip_timeout_s) + " s", &ArcosStatus::timeouts);
      return "";
    }

    auto deadline = std::min({next_pulse, next_resend, expires + std::chrono::milliseconds(1),
                              last_good_sip + Seconds(options_.sip_timeout_s),
                              now + std::chrono::milliseconds(100)});
    std::string bytes;
    const serial::ReadStatus st = port->ReadBytes(deadline, &bytes, &error, wake_pipe_[0]);
    if (st == serial::ReadStatus::kError) {
      Fail(error, &ArcosStatus::io_errors);
      return "";
    }
    char drain[64];
    while (wake_pipe_[0] >= 0 && ::read(wake_pipe_[0], drain, sizeof(drain)) > 0) {
    }
    now = Clock::now();
    framer_.Feed(bytes, now);
    std::string data;
    while (framer_.Next(&data, now)) {
      if (HandlePacket(data, now)) {
        last_good_sip = now;
        *served = true;
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const PacketFramer::Counters& c = framer_.counters();
    status_.bad_checksum = c.bad_checksum;
    status_.truncated = c.truncated + c.bad_length;
    status_.skipped_bytes = c.skipped_bytes;
  }
  // Leave the robot stopped and closed for the next client.
  Send(port, IntCommandPacket(cmd::kVel, 0), &error);
  Send(port, IntCommandPacket(cmd::kRVel, 0), &error);
  Send(port, CommandPacket(cmd::kClose), &error);
  return "";
}

bool ArcosDriver::HandlePacket(const std::string& data, Clock::time_point now) {
  if (data.empty() || !IsStandardSip(static_cast<uint8_t>(data[0]))) return false;  // other packet types
  std::string why;
  const std::optional<StandardSip> sip = DecodeSip(data, &why);
  if (!sip) {
    Fail(why, &ArcosStatus::malformed);
    return false;
  }
  odometry_.Update(sip->x, sip->y, sip->th);
  ArcosStatus copy;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ArcosStatus& s = status_;
    s.pose = odometry_.pose();
    s.left_vel_mm_s = params_.vel_conv_factor * sip->left_vel;
    s.right_vel_mm_s = params_.vel_conv_factor * sip->right_vel;
    s.vel_mm_s = (s.left_vel_mm_s + s.right_vel_mm_s) / 2.0;
    // ARCOS reports the rotation itself; older firmware leaves it to the
    // wheel speeds (ArRobot::processMotorPacket).
    s.rot_vel_deg_s = sip->rot_vel_x10
                          ? *sip->rot_vel_x10 / 10.0
                          : (s.right_vel_mm_s - s.left_vel_mm_s) / 2.0 *
                                params_.diff_conv_factor * 180.0 / kPi;
    s.battery_v = sip->battery_x10 ? *sip->battery_x10 * 0.1 : sip->battery * 0.1;
    s.motors_enabled = sip->motors_enabled();
    s.moving = sip->type == kSipMoving;
    s.left_stalled = sip->left_stalled();
    s.right_stalled = sip->right_stalled();
    s.front_bumpers = sip->front_bumpers();
    s.rear_bumpers = sip->rear_bumpers();
    for (const SonarReading& r : sip->sonars) {
      s.sonar_mm[r.number] = params_.range_conv_factor * r.range;
    }
    s.stamp_s = SystemNowS();
    ++s.sips;
    last_sip_ = now;
    have_sip_ = true;
    if (link_was_lost_) {
      s.last_reconnect_s = std::chrono::duration<double>(now - link_lost_).count();
      link_was_lost_ = false;
    }
    s.seconds_since_last_sip = 0.0;
    copy = s;
  }
  if (on_sip_) on_sip_(copy);
  return true;
}

}  // namespace arcos
}  // namespace bayes_imitation
