#include "bayes_imitation/sim/simulator.h"

#include <cmath>
#include <stdexcept>

#include "bayes_imitation/sim/urdf_mount.h"

namespace bayes_imitation {
namespace sim {
namespace {

constexpr double kMmToM = 0.001;
constexpr double kDegToRad = M_PI / 180.0;

b2Vec2 ToB2(double x_mm, double y_mm) {
  return b2Vec2(static_cast<float>(x_mm * kMmToM), static_cast<float>(y_mm * kMmToM));
}

b2Transform ToTransform(const Pose2D& pose) {
  return b2Transform(ToB2(pose.x_mm, pose.y_mm), b2Rot(static_cast<float>(pose.theta_deg * kDegToRad)));
}

// Obstacle index + 1 stored in a fixture's user data (0: the robot).
uintptr_t ObstacleTag(const b2Fixture* fixture) {
  return const_cast<b2Fixture*>(fixture)->GetUserData().pointer;  // Box2D 2.4.1 has no const getter
}

}  // namespace

// Counts the robot's touching contacts and records when and where each starts.
class RobotContactListener : public b2ContactListener {
 public:
  RobotContactListener(const b2Body* robot, const std::vector<std::string>* names, const Simulator* sim)
      : robot_(robot), names_(names), sim_(sim) {}

  void BeginContact(b2Contact* contact) override {
    const b2Fixture* other = Other(contact);
    if (other == nullptr) return;
    ++touching_;
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);
    const int points = contact->GetManifold()->pointCount;
    BumpEvent bump;
    // Contacts begin inside Step(); the step ends at time_s() + dt.
    bump.time_s = sim_->time_s() + sim_->time_step_s();
    if (points > 0) {
      double x = 0, y = 0;
      for (int i = 0; i < points; ++i) {
        x += manifold.points[i].x;
        y += manifold.points[i].y;
      }
      bump.where = PointMm{1000.0 * x / points, 1000.0 * y / points};
    } else {
      const b2Vec2 p = robot_->GetPosition();
      bump.where = PointMm{1000.0 * p.x, 1000.0 * p.y};
    }
    const uintptr_t tag = ObstacleTag(other);
    bump.obstacle = tag > 0 && tag <= names_->size() ? (*names_)[tag - 1] : "?";
    bumps_.push_back(bump);
  }

  void EndContact(b2Contact* contact) override {
    if (Other(contact) != nullptr && touching_ > 0) --touching_;
  }

  int touching() const { return touching_; }
  const std::vector<BumpEvent>& bumps() const { return bumps_; }

 private:
  const b2Fixture* Other(b2Contact* contact) const {
    const b2Fixture* a = contact->GetFixtureA();
    const b2Fixture* b = contact->GetFixtureB();
    if (a->GetBody() == robot_) return b;
    if (b->GetBody() == robot_) return a;
    return nullptr;
  }

  const b2Body* robot_;
  const std::vector<std::string>* names_;
  const Simulator* sim_;
  int touching_ = 0;
  std::vector<BumpEvent> bumps_;
};

Simulator::Simulator(const WorldSpec& world, const SimOptions& options)
    : spec_(world),
      time_step_s_(world.physics.time_step_s),
      steps_per_scan_(static_cast<int>(std::lround(1.0 / (world.robot.laser.rate_hz * time_step_s_)))),
      laser_enabled_(options.laser_enabled),
      odometry_options_(options.odometry),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      drive_(world.robot) {
  // Walls and obstacles are fixtures of one static body, tagged by index.
  b2BodyDef static_def;
  static_body_ = world_->CreateBody(&static_def);
  std::vector<Obstacle> all = ArenaWalls(spec_);
  all.insert(all.end(), spec_.obstacles.begin(), spec_.obstacles.end());
  for (const Obstacle& obstacle : all) {
    std::vector<b2Vec2> points;
    for (const PointMm& p : obstacle.vertices) points.push_back(ToB2(p.x_mm, p.y_mm));
    b2PolygonShape shape;
    shape.Set(points.data(), static_cast<int32>(points.size()));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = 0.3f;
    obstacle_names_.push_back(obstacle.name);
    fixture.userData.pointer = obstacle_names_.size();
    static_body_->CreateFixture(&fixture);
  }

  // The robot: a dynamic bullet body (continuous collision, no tunnelling)
  // whose velocity the diff drive overwrites every step.
  b2BodyDef robot_def;
  robot_def.type = b2_dynamicBody;
  robot_def.bullet = true;
  robot_def.allowSleep = false;
  robot_ = world_->CreateBody(&robot_def);
  const double length_m = spec_.robot.length_mm * kMmToM, width_m = spec_.robot.width_mm * kMmToM;
  // Box2D keeps a skin of b2_polygonRadius around every polygon and lets
  // contacts settle b2_linearSlop deep into it, so two bodies rest
  // (2 * radius - slop) apart. Shrinking the robot's core by that much (the
  // walls keep their true faces, which the laser sees) makes the real
  // footprint stop at the wall instead of 15 mm short of it.
  const double skin_m = 2.0 * b2_polygonRadius - b2_linearSlop;
  footprint_.SetAsBox(static_cast<float>(length_m / 2 - skin_m), static_cast<float>(width_m / 2 - skin_m));
  b2FixtureDef robot_fixture;
  robot_fixture.shape = &footprint_;
  robot_fixture.density = static_cast<float>(spec_.robot.mass_kg / (length_m * width_m));
  robot_fixture.friction = 0.3f;
  robot_fixture.restitution = 0.0f;
  robot_->CreateFixture(&robot_fixture);

  contacts_ = std::make_unique<RobotContactListener>(robot_, &obstacle_names_, this);
  world_->SetContactListener(contacts_.get());

  LaserParams laser = spec_.robot.laser;
  if (options.noise_stddev_mm) laser.noise_stddev_mm = *options.noise_stddev_mm;
  if (options.dropout_probability) laser.dropout_probability = *options.dropout_probability;
  const Pose2D mount = MountFromUrdf(spec_.robot.urdf, spec_.robot.base_frame, laser.frame);
  laser_ = std::make_unique<SimLaser>(laser, mount, options.seed);

  const std::string start = options.start_pose.value_or(spec_.start_poses.front().first);
  const Pose2D pose = StartPose(spec_, start);
  if (!PlaceRobot(pose)) {
    throw WorldError(spec_.file, 0, "start_poses." + start, "robot footprint overlaps a wall or obstacle");
  }
  StartOdometryAt(pose);  // PlaceRobot took the first scan
}

Simulator::~Simulator() {
  // Detach the listener before the world (declared earlier) is destroyed.
  world_->SetContactListener(nullptr);
}

void Simulator::StartOdometryAt(const Pose2D& true_pose) {
  odometry_ = odometry_options_.origin == OdometryOrigin::kStart ? Pose2D{} : true_pose;
}

bool Simulator::PoseIsFree(const Pose2D& pose) const {
  const b2Transform robot = ToTransform(pose);
  for (const b2Fixture* f = static_body_->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    if (b2TestOverlap(&footprint_, 0, f->GetShape(), 0, robot, static_body_->GetTransform())) {
      return false;
    }
  }
  return true;
}

bool Simulator::PlaceRobot(const Pose2D& pose) {
  if (!PoseIsFree(pose)) return false;
  robot_->SetTransform(ToB2(pose.x_mm, pose.y_mm), static_cast<float>(pose.theta_deg * kDegToRad));
  robot_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  robot_->SetAngularVelocity(0.0f);
  drive_.Reset();
  if (laser_enabled_) TakeScan();
  return true;
}

std::optional<Pose2D> Simulator::SampleStartPose(const StartRegion& region, std::mt19937_64* rng,
                                                 double min_clearance_mm) const {
  std::uniform_real_distribution<double> x(region.x_mm.first, region.x_mm.second);
  std::uniform_real_distribution<double> y(region.y_mm.first, region.y_mm.second);
  std::uniform_real_distribution<double> theta(region.theta_deg.first, region.theta_deg.second);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Pose2D pose;
    pose.x_mm = x(*rng);
    pose.y_mm = y(*rng);
    pose.theta_deg = theta(*rng);
    if (!PoseIsFree(pose)) continue;
    // Clearance straight ahead from the robot's front edge.
    const double heading = pose.theta_deg * kDegToRad;
    const double front = spec_.robot.length_mm / 2;
    const b2Vec2 from = ToB2(pose.x_mm + front * std::cos(heading), pose.y_mm + front * std::sin(heading));
    const b2Vec2 to = ToB2(pose.x_mm + (front + min_clearance_mm) * std::cos(heading),
                           pose.y_mm + (front + min_clearance_mm) * std::sin(heading));
    b2RayCastInput input{from, to, 1.0f};
    bool blocked = false;
    for (const b2Fixture* f = static_body_->GetFixtureList(); f != nullptr && !blocked; f = f->GetNext()) {
      b2RayCastOutput output;
      blocked = f->RayCast(&output, input, 0);
    }
    if (!blocked) return pose;
  }
  return std::nullopt;
}

void Simulator::Step() {
  const Twist2D& wheels = drive_.Step(time_step_s_);
  const b2Vec2 before = robot_->GetPosition();
  const float before_angle = robot_->GetAngle();
  const float v = static_cast<float>(wheels.trans_mm_s * kMmToM);
  // Along the mid-step heading: the chord of the arc this step drives, so a
  // constant twist traces the analytic circle instead of lagging behind it.
  const float mid_angle = before_angle + 0.5f * static_cast<float>(wheels.rot_deg_s * kDegToRad * time_step_s_);
  robot_->SetLinearVelocity(b2Vec2(v * std::cos(mid_angle), v * std::sin(mid_angle)));
  robot_->SetAngularVelocity(static_cast<float>(wheels.rot_deg_s * kDegToRad));
  world_->Step(static_cast<float>(time_step_s_), spec_.physics.velocity_iterations,
               spec_.physics.position_iterations);
  ++steps_;

  // Odometry integrates the body's motion in its own frame (wheel encoders
  // see the real motion; a lift-and-replace is invisible to them).
  const b2Vec2 after = robot_->GetPosition();
  const double dx = (after.x - before.x) * 1000.0, dy = (after.y - before.y) * 1000.0;
  const double c = std::cos(before_angle), s = std::sin(before_angle);
  double forward = c * dx + s * dy, left = -s * dx + c * dy;
  double turn_deg = (robot_->GetAngle() - before_angle) / kDegToRad;
  const double step_mm = std::hypot(dx, dy);
  // The errors of a real robot's encoders (the branches keep a perfect
  // odometry's arithmetic exactly as it was).
  if (odometry_options_.scale_error != 0.0) {
    forward *= 1.0 + odometry_options_.scale_error;
    left *= 1.0 + odometry_options_.scale_error;
  }
  if (odometry_options_.drift_deg_per_m != 0.0) turn_deg += odometry_options_.drift_deg_per_m * step_mm / 1000.0;
  const double odom_heading = odometry_.theta_deg * kDegToRad;
  odometry_.x_mm += std::cos(odom_heading) * forward - std::sin(odom_heading) * left;
  odometry_.y_mm += std::sin(odom_heading) * forward + std::cos(odom_heading) * left;
  odometry_.theta_deg = std::remainder(odometry_.theta_deg + turn_deg, 360.0);
  travelled_mm_ += step_mm;

  if (laser_enabled_ && steps_ % steps_per_scan_ == 0) TakeScan();
}

void Simulator::StepFor(double seconds) {
  const int64_t steps = std::llround(seconds / time_step_s_);
  for (int64_t i = 0; i < steps; ++i) Step();
}

void Simulator::TakeScan() {
  latest_scan_ = laser_->Sense(*world_, robot_, time_s());
  ++scan_count_;
}

Pose2D Simulator::TruePose() const {
  const b2Vec2 p = robot_->GetPosition();
  Pose2D pose;
  pose.x_mm = 1000.0 * p.x;
  pose.y_mm = 1000.0 * p.y;
  pose.theta_deg = std::remainder(robot_->GetAngle() / kDegToRad, 360.0);
  return pose;
}

const std::vector<BumpEvent>& Simulator::bumps() const { return contacts_->bumps(); }

void Simulator::SetVel(double mm_per_s) {
  drive_.SetCommand(Twist2D{mm_per_s, drive_.command().rot_deg_s});
}

void Simulator::SetRotVel(double deg_per_s) {
  drive_.SetCommand(Twist2D{drive_.command().trans_mm_s, deg_per_s});
}

double Simulator::GetVel() const {
  const b2Vec2 v = robot_->GetLinearVelocity();
  const float a = robot_->GetAngle();
  return 1000.0 * (std::cos(a) * v.x + std::sin(a) * v.y) + 0.0;  // + 0.0: no "-0" in logs
}

double Simulator::GetRotVel() const { return robot_->GetAngularVelocity() / kDegToRad + 0.0; }

bool Simulator::IsBumped() const { return contacts_->touching() > 0; }

bool Simulator::IsStalled() const {
  // The motors push but the body does not follow: held by a wall.
  const Twist2D& wheels = drive_.velocity();
  const bool trans_stalled = std::abs(wheels.trans_mm_s) > 20.0 && std::abs(GetVel()) < 0.5 * std::abs(wheels.trans_mm_s);
  const bool rot_stalled = std::abs(wheels.rot_deg_s) > 5.0 && std::abs(GetRotVel()) < 0.5 * std::abs(wheels.rot_deg_s);
  return IsBumped() && (trans_stalled || rot_stalled);
}

}  // namespace sim
}  // namespace bayes_imitation
