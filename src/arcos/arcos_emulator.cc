#include "bayes_imitation/arcos/arcos_emulator.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "bayes_imitation/serial/emulator_control.h"
#include "bayes_imitation/sim/diff_drive.h"

namespace bayes_imitation {
namespace arcos {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

ArcosEmulator::ArcosEmulator(ArcosEmulatorOptions options, RobotWorld* world)
    : options_(std::move(options)), world_(world), pty_(options_.link_path) {
  const RobotParams& r = options_.robot;
  counters_.max_vel_mm_s = r.max_trans_mm_s;
  counters_.max_rot_deg_s = r.max_rot_deg_s;
  counters_.trans_accel_mm_s2 = r.trans_accel_mm_s2;
  counters_.trans_decel_mm_s2 = r.trans_decel_mm_s2;
  counters_.rot_accel_deg_s2 = r.rot_accel_deg_s2;
  counters_.rot_decel_deg_s2 = r.rot_decel_deg_s2;
  x_offset_ = options_.boot_x & 0x7FFF;
  y_offset_ = options_.boot_y & 0x7FFF;
  th_offset_ = options_.boot_th;
}

ArcosEmulator::~ArcosEmulator() { Stop(); }

bool ArcosEmulator::Start(std::string* error) {
  if (thread_.joinable()) return true;
  if (!pty_.Open(error)) return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    slave_path_ = pty_.slave_path();
    ++counters_.devices;
  }
  if (options_.on_device) options_.on_device(pty_.slave_path());
  stop_ = false;
  last_ramp_ = last_packet_ = next_sip_ = silent_until_ = Clock::now();
  thread_ = std::thread([this] { Run(); });
  return true;
}

void ArcosEmulator::Stop() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  pty_.Close();
  std::lock_guard<std::mutex> lock(mutex_);
  slave_path_.clear();
}

std::string ArcosEmulator::SlavePath() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slave_path_;
}

ArcosEmulatorCounters ArcosEmulator::Counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

bool ArcosEmulator::WaitFor(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
  return !stop_;
}

void ArcosEmulator::InjectFault(ArcosFault fault, double amount) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    faults_.Add(fault, amount);
  }
  wake_.notify_all();
}

bool ArcosEmulator::ApplyControlCommand(const std::string& line, std::string* message) {
  const std::optional<serial::FaultCommand> command = serial::ParseFaultCommand(line, message);
  if (!command) return false;
  double amount = command->amount;
  if (command->fault == serial::LinkFault::kGarbage && !command->amount_given) amount = 16;
  InjectFault(command->fault, amount);
  *message = "injected " + command->word + " " + std::to_string(amount);
  return true;
}

void ArcosEmulator::Send(const std::string& bytes) { pty_.Write(bytes); }

void ArcosEmulator::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (counters_.open) ++counters_.closes;
  counters_.open = false;
  counters_.motors_enabled = false;
  cmd_vel_ = cmd_rot_ = 0.0;
  sync_state_ = 0;
}

void ArcosEmulator::HandlePacket(const std::string& data, Clock::time_point now) {
  std::string error;
  const std::optional<Command> c = DecodeCommand(data, &error);
  if (c && options_.on_command) options_.on_command(*c);
  std::unique_lock<std::mutex> lock(mutex_);
  if (!c) {
    ++decode_errors_;
    return;
  }
  ++counters_.commands;
  last_packet_ = now;
  watchdog_tripped_ = false;
  if (!counters_.open) {
    // The SYNC handshake: echo SYNC0 and SYNC1, answer SYNC2 with the
    // identity; OPEN only after it. Out of order starts over.
    if (sync_state_ == 3 && c->number == cmd::kOpen) {
      counters_.open = true;
      counters_.motors_enabled = false;  // motors come up disabled after OPEN
      ++counters_.opens;
      cmd_vel_ = cmd_rot_ = 0.0;
      next_sip_ = now;
      return;
    }
    if (c->number == cmd::kSync0) {
      sync_state_ = 1;
    } else if (c->number == sync_state_ && sync_state_ <= 2) {
      ++sync_state_;
    } else {
      sync_state_ = 0;
      return;
    }
    lock.unlock();
    if (c->number == cmd::kSync2) {
      Send(EncodePacket(EncodeSync2Reply(
          {options_.name, options_.params.robot_class, options_.params.subclass})));
    } else {
      Send(CommandPacket(c->number));
    }
    return;
  }
  // Open: SYNC0 is PULSE (answered by the SIPs alone), SYNC1 is OPEN.
  const double v = c->value;
  switch (c->number) {
    case cmd::kPulse:
    case cmd::kOpen: break;
    case cmd::kClose:
      lock.unlock();
      Close();
      return;
    case cmd::kEnable:
      counters_.motors_enabled = c->value != 0;
      if (!counters_.motors_enabled) cmd_vel_ = cmd_rot_ = 0.0;
      break;
    case cmd::kSetO: {
      world_->ResetOdometry();
      x_offset_ = y_offset_ = 0;
      th_offset_ = 0;
      break;
    }
    // The robot file holds the firmware's top values: SETV / SETA lower them.
    case cmd::kSetV: counters_.max_vel_mm_s = std::clamp(v, 0.0, options_.robot.max_trans_mm_s); break;
    case cmd::kSetRV: counters_.max_rot_deg_s = std::clamp(v, 0.0, options_.robot.max_rot_deg_s); break;
    case cmd::kSetA:
      if (v >= 0) counters_.trans_accel_mm_s2 = std::min(v, options_.robot.trans_accel_mm_s2);
      else counters_.trans_decel_mm_s2 = std::min(-v, options_.robot.trans_decel_mm_s2);
      break;
    case cmd::kSetRA:
      if (v >= 0) counters_.rot_accel_deg_s2 = std::min(v, options_.robot.rot_accel_deg_s2);
      else counters_.rot_decel_deg_s2 = std::min(-v, options_.robot.rot_decel_deg_s2);
      break;
    case cmd::kVel: cmd_vel_ = v; break;
    case cmd::kRVel: cmd_rot_ = v; break;
    case cmd::kVel2: {
      double left, right;
      DecodeVel2(c->value, options_.params.vel2_divisor, &left, &right);
      cmd_vel_ = (left + right) / 2.0;
      cmd_rot_ = (right - left) / 2.0 * options_.params.diff_conv_factor * 180.0 / kPi;
      break;
    }
    default: break;  // commands this emulator does not model are ignored, as ARCOS does
  }
}

void ArcosEmulator::UpdateMotors(Clock::time_point now) {
  const double dt = std::chrono::duration<double>(now - last_ramp_).count();
  last_ramp_ = now;
  double vel = 0.0, rot = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (counters_.open && now - last_packet_ > std::chrono::duration<double>(options_.watchdog_s)) {
      // The firmware's watchdog: no packet for 2 s, stop until commanded again.
      if (!watchdog_tripped_) ++counters_.watchdog_stops;
      watchdog_tripped_ = true;
      cmd_vel_ = cmd_rot_ = 0.0;
    }
    const bool drive = counters_.open && counters_.motors_enabled;
    const double target_vel =
        drive ? std::clamp(cmd_vel_, -counters_.max_vel_mm_s, counters_.max_vel_mm_s) : 0.0;
    const double target_rot =
        drive ? std::clamp(cmd_rot_, -counters_.max_rot_deg_s, counters_.max_rot_deg_s) : 0.0;
    if (!counters_.motors_enabled) {
      ramp_vel_ = ramp_rot_ = 0.0;  // disabled motors: no drive at all
    } else {
      ramp_vel_ = sim::RampTowards(ramp_vel_, target_vel, counters_.trans_accel_mm_s2,
                                   counters_.trans_decel_mm_s2, dt);
      ramp_rot_ = sim::RampTowards(ramp_rot_, target_rot, counters_.rot_accel_deg_s2,
                                   counters_.rot_decel_deg_s2, dt);
    }
    counters_.commanded_vel_mm_s = cmd_vel_;
    counters_.commanded_rot_deg_s = cmd_rot_;
    counters_.target_vel_mm_s = ramp_vel_;
    counters_.target_rot_deg_s = ramp_rot_;
    vel = ramp_vel_;
    rot = ramp_rot_;
  }
  world_->SetCommand(vel, rot);
}

void ArcosEmulator::SendSip(Clock::time_point) {
  const ArcosParams& p = options_.params;
  const BaseState b = world_->State();
  StandardSip sip;
  bool enabled;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    enabled = counters_.motors_enabled;
    // The boot pose composed with the odometry: the counters of a robot that
    // was switched on at (boot_x, boot_y, boot_th) in its own units.
    const double bth = th_offset_ * p.angle_conv_factor;
    const double ox = b.odometry.x_mm / p.dist_conv_factor, oy = b.odometry.y_mm / p.dist_conv_factor;
    const long x = std::lround(x_offset_ + std::cos(bth) * ox - std::sin(bth) * oy);
    const long y = std::lround(y_offset_ + std::sin(bth) * ox + std::cos(bth) * oy);
    sip.x = static_cast<uint16_t>(x & 0x7FFF);  // two's complement: negative wraps too
    sip.y = static_cast<uint16_t>(y & 0x7FFF);
    long th = (th_offset_ + std::lround(b.odometry.theta_deg * kPi / 180.0 / p.angle_conv_factor)) % 4096;
    if (th < 0) th += 4096;
    sip.th = static_cast<int16_t>(th);
  }
  // Wheel speeds that give the body's velocities (the inverse of ARIA's
  // rot = (right - left) / 2 * DiffConvFactor).
  const double half_diff = b.rot_vel_deg_s * kPi / 180.0 / p.diff_conv_factor;
  sip.left_vel = static_cast<int16_t>(std::lround((b.vel_mm_s - half_diff) / p.vel_conv_factor));
  sip.right_vel = static_cast<int16_t>(std::lround((b.vel_mm_s + half_diff) / p.vel_conv_factor));
  const bool moving = std::abs(b.vel_mm_s) > 0.5 || std::abs(b.rot_vel_deg_s) > 0.05;
  sip.type = moving ? kSipMoving : kSipStopped;
  sip.battery = static_cast<uint8_t>(std::lround(options_.battery_v * 10.0));
  // A P3-DX without a bump ring reports a bump as both wheels stalled.
  sip.stall_bumpers = (b.bumped || b.stalled) ? 0x0101 : 0x0000;
  sip.control = sip.th;
  sip.flags = enabled ? 0x0001 : 0x0000;
  sip.compass = 0;
  const std::vector<double> sonar = world_->SonarRangesMm();
  for (int i = 0; i < options_.sonars_per_sip && !sonar.empty(); ++i) {
    const int n = next_sonar_++ % static_cast<int>(sonar.size());
    sip.sonars.push_back({n, static_cast<uint16_t>(std::lround(sonar[n] / p.range_conv_factor))});
  }
  next_sonar_ %= std::max<int>(1, static_cast<int>(sonar.size()));
  sip.has_io = options_.arcos_blocks;
  if (sip.has_io) {
    sip.battery_x10 = static_cast<uint16_t>(std::lround(options_.battery_v * 10.0));
    sip.charge_state = 0;
    sip.rot_vel_x10 = static_cast<int16_t>(std::lround(b.rot_vel_deg_s * 10.0));
    sip.fault_flags = 0;
  }

  std::string packet = EncodePacket(EncodeSip(sip));
  int garbage = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<ArcosFault> fault = faults_.TakePacketFault();
    if (fault == ArcosFault::kBadChecksum) {
      packet.back() = static_cast<char>(packet.back() ^ 0x5A);
    } else if (fault == ArcosFault::kTruncated) {
      packet.resize(packet.size() / 2);
    }
    garbage = faults_.TakeGarbage();
    ++counters_.sips;
  }
  std::string out;
  for (int i = 0; i < garbage; ++i) out.push_back(static_cast<char>("\xFA\x13\x37\xFB\x00\xFF"[i % 6]));
  Send(out + packet);
}

void ArcosEmulator::Run() {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.sip_period_s));
  while (!stop_) {
    double disconnect_s = 0.0, silence_s = 0.0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      faults_.TakeOutages(&disconnect_s, &silence_s);
    }
    if (disconnect_s > 0.0) {
      // Unplugged: the robot keeps its state (still open: nobody said CLOSE)
      // and its watchdog stops the motors; a new device appears later.
      pty_.Close();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        slave_path_.clear();
      }
      const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(disconnect_s));
      while (Clock::now() < until) {
        if (!WaitFor(0.02)) return;
        UpdateMotors(Clock::now());
      }
      std::string error;
      while (!pty_.Open(&error)) {
        std::fprintf(stderr, "arcos_emulator: %s\n", error.c_str());
        if (!WaitFor(0.5)) return;
      }
      framer_.Clear();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        slave_path_ = pty_.slave_path();
        ++counters_.devices;
      }
      if (options_.on_device) options_.on_device(pty_.slave_path());
      continue;
    }
    auto now = Clock::now();
    if (silence_s > 0.0) {
      silent_until_ = now + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(silence_s));
    }
    const bool silent = now < silent_until_;
    pollfd pfd{pty_.master_fd(), POLLIN, 0};
    const int wait_ms = static_cast<int>(std::clamp<long long>(
        std::chrono::duration_cast<std::chrono::milliseconds>(next_sip_ - now).count(), 0, 10));
    if (::poll(&pfd, 1, wait_ms) > 0 && (pfd.revents & POLLIN)) {
      char chunk[512];
      const ssize_t n = ::read(pty_.master_fd(), chunk, sizeof(chunk));
      if (n > 0 && !silent) framer_.Feed(std::string_view(chunk, static_cast<size_t>(n)), Clock::now());
    }
    now = Clock::now();
    std::string data;
    while (framer_.Next(&data, now)) HandlePacket(data, now);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      counters_.bad_packets =
          framer_.counters().bad_checksum + framer_.counters().truncated + decode_errors_;
    }
    UpdateMotors(now);
    bool open;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open = counters_.open;
    }
    if (now >= next_sip_) {
      if (open && !silent) SendSip(now);
      next_sip_ += period;
      if (next_sip_ < now) next_sip_ = now + period;
    }
  }
}

}  // namespace arcos
}  // namespace bayes_imitation
