#include "app/freespace_run.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "free_space/free_space_machine.hpp"
#include "free_space/free_space_robot.hpp"
#include "freespace/laser_labeler.hpp"
#include "hal/clock.hpp"
#include "sim/laser_scanner.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/scene.hpp"
#include "sim/wheeled_robot.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr double kControlPeriodS = 0.05;

// The route's operator as the machine sees it: it can start over, and it
// says how long the drive is so frames can be spaced along it.
class SimOperator final : public free_space::Operator {
 public:
  SimOperator(const world::World& world, const sim::WheeledParams& params,
              const sim::WheeledRobot& robot)
      : robot_(robot),
        speed_mps_(world.wheeled().route_speed_mps() > 0 ? world.wheeled().route_speed_mps()
                                                         : 0.35),
        turn_radps_(params.max_turn_radps),
        route_(sim::routeOperator(world, params)) {
    forward_.push_back({world.start().x_m(), world.start().y_m(), 0.0});
    for (const auto& p : world.wheeled().route()) {
      length_ += std::hypot(p.x_m() - forward_.back().x_m, p.y_m() - forward_.back().y_m);
      forward_.push_back({p.x_m(), p.y_m(), 0.0});
    }
  }
  void restart(bool reversed) override {
    std::vector<hal::Pose2D> way(forward_.begin() + 1, forward_.end());
    if (reversed) way.assign(forward_.rbegin() + 1, forward_.rend());
    route_ = sim::RouteOperator(way, speed_mps_, turn_radps_);
  }
  hal::WalkCommand command() override { return route_.command(robot_.truePose()); }
  bool finished() const override { return route_.done(); }
  double routeLength() const override { return length_; }

 private:
  const sim::WheeledRobot& robot_;
  double speed_mps_;
  double turn_radps_;
  std::vector<hal::Pose2D> forward_;  // start, then the route's waypoints
  sim::RouteOperator route_;
  double length_ = 0.0;
};

class TransitionLog final : public hsm::Observer {
 public:
  TransitionLog(const free_space::Machine& machine, const hal::Clock& clock, FreeSpaceRun& run,
                const std::function<void(const std::string&)>& log, hsm::Observer* also)
      : machine_(machine), clock_(clock), run_(run), log_(log), also_(also) {}
  void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId event) override {
    if (also_ != nullptr) also_->onTransition(from, to, event);
    char line[160];
    std::snprintf(line, sizeof line, "%7.1f s  %s -> %s  (%s)", clock_.nowUs() * 1e-6,
                  machine_.state(from).name, machine_.state(to).name,
                  free_space::eventNames()[event]);
    run_.transitions.emplace_back(line);
    if (log_) log_(line);
  }

 private:
  const free_space::Machine& machine_;
  const hal::Clock& clock_;
  FreeSpaceRun& run_;
  const std::function<void(const std::string&)>& log_;
  hsm::Observer* also_;
};

}  // namespace

base::Expected<FreeSpaceRun> runFreeSpace(const world::World& world,
                                          const FreeSpaceRunOptions& options) {
  if (!world.has_wheeled())
    return base::Error{world.name() + ": no `wheeled` section: not a free-space world"};
  if (world.wheeled().route_size() == 0)
    return base::Error{world.name() + ": wheeled.route is empty: the robot has nowhere to drive"};
  const auto wall_start = std::chrono::steady_clock::now();
  auto scene = sim::buildScene(world);
  if (!scene) return base::Error{world.name() + ": " + scene.error()};
  const sim::WheeledParams wheeled = sim::wheeledParams(world);
  const hal::OmniIntrinsics omni = planning::omniIntrinsics(world);
  const sim::LaserParams laser_params = sim::laserParams(world);

  hal::ManualClock clock;
  const hal::Pose2D start{world.start().x_m(), world.start().y_m(),
                          world.start().theta_deg() * M_PI / 180.0};
  sim::WheeledRobot robot(scene.value(), wheeled, start, options.seed * 7919 + 1);
  sim::OmniRenderer renderer(scene.value(), omni, sim::omniBody(wheeled));
  sim::SimOmniCamera camera(renderer, robot, clock, options.seed * 104729 + 2);
  sim::SimLaser laser(scene.value(), laser_params, robot, clock, options.seed * 1299709 + 3);
  SimOperator op(world, wheeled, robot);

  free_space::FreeSpaceRobotParams params;
  params.laser_mount = {laser_params.mount_x_m, 0.0, 0.0};
  params.seed = options.seed;
  params.max_attempts = options.max_attempts;
  params.trainer = options.trainer;
  free_space::FreeSpaceRobot context(camera, laser, robot, op, params);
  if (options.model) {
    auto model = freespace::FreeSpaceClassifier::fromMessage(*options.model);
    if (!model) return base::Error{"the loaded model: " + model.error()};
    context.useModel(std::move(model).value());
  }
  context.setTruthSource([&camera](cv::Mat& truth) {
    const sim::OmniView& view = camera.lastView();
    truth.create(view.frame.height_px, view.frame.width_px, CV_8UC1);
    for (size_t i = 0; i < view.truth.size(); ++i) {
      const auto c = static_cast<sim::OmniClass>(view.truth[i]);
      truth.data[i] = c == sim::OmniClass::kFloor      ? freespace::kFree
                      : c == sim::OmniClass::kObstacle ? freespace::kObstacle
                                                       : freespace::kUnknown;
    }
  });
  FreeSpaceRun run;
  run.world = world.name();
  context.setPublisher([&](const freespace::FreeSpaceClassifier& c, const auto& test) {
    if (options.hook != nullptr)
      options.hook->onPublish(c, test, context.birdEye().validMask(),
                              context.birdEye().metresPerPixel());
  });

  free_space::Machine machine(free_space::states(), free_space::transitions(),
                              free_space::eventNames(), free_space::kIdle, context, clock);
  if (options.hook != nullptr) options.hook->onStart(clock);
  TransitionLog log(machine, clock, run, options.log,
                    options.hook != nullptr ? options.hook->observer() : nullptr);
  machine.setObserver(&log);
  machine.start();
  machine.post(hsm::Event::of(free_space::kStart));
  machine.run();
  bool faulted = false;
  const auto finished = [&] {
    const hsm::StateId s = machine.active();
    return s == free_space::kDone || s == free_space::kFailed || s == free_space::kAborted;
  };
  while (!finished() && clock.nowUs() * 1e-6 < options.max_time_s) {
    robot.advance(kControlPeriodS);
    if (robot.stalled()) run.stalled_s += kControlPeriodS;
    clock.advanceSeconds(kControlPeriodS);
    const bool frame = context.sense();
    if (context.laserFault() != faulted) {
      faulted = context.laserFault();
      machine.post(hsm::Event::of(faulted ? free_space::kHalFault : free_space::kRecovered));
    }
    if (frame) machine.post(hsm::Event::of(free_space::kFrame));
    machine.post(hsm::Event::of(free_space::kTick));
    machine.run();
    if (options.hook != nullptr) options.hook->onStep(machine.activePath(), machine.active());
  }
  run.final_state = machine.state(machine.active()).name;
  run.ok = machine.active() == free_space::kDone;
  if (!run.ok) {
    run.error = !context.trainError().empty() ? context.trainError()
                : finished()                  ? "the model did not validate (F " +
                                   std::to_string(context.testScores().laser.f()) + ")"
                             : "time limit reached in " + run.final_state;
  }
  run.sim_time_s = clock.nowUs() * 1e-6;
  run.travelled_m = context.travelled();
  run.attempts = context.attempts();
  run.bird_eye_metres_per_px = context.birdEye().metresPerPixel();
  run.valid = context.birdEye().validMask().clone();
  run.train = context.trainingViews();
  run.held_out = context.heldOutViews();
  run.test = context.testViews();
  run.test_scores = context.testScores();
  run.label_quality = context.labelQuality();
  run.last_omni = camera.lastView().frame;
  run.classifier = context.takeClassifier();
  run.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (options.hook != nullptr) options.hook->onEnd(run);
  return run;
}

}  // namespace autochroma::app
