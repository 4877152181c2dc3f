#include "app/freespace_run.hpp"

#include <chrono>

#include "free_space/free_space_machine.hpp"
#include "free_space/free_space_robot.hpp"
#include "freespace/laser_labeler.hpp"
#include "hal/clock.hpp"

namespace autochroma::app {
namespace {

constexpr double kControlPeriodS = 0.05;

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

base::Expected<FreeSpaceRun> runFreeSpace(hal::RobotHal& robot, free_space::Operator& op,
                                          const hal::Pose2D& laser_mount,
                                          const FreeSpaceRunOptions& options) {
  if (robot.omniCamera() == nullptr || robot.rangeSensor() == nullptr)
    return base::Error{
        "free space is learnt with an omnidirectional camera and a laser: "
        "this robot lacks one"};
  const auto wall_start = std::chrono::steady_clock::now();
  hal::OmniCamera& camera = *robot.omniCamera();
  hal::RangeSensor& laser = *robot.rangeSensor();
  const hal::Clock& clock = robot.clock();

  free_space::FreeSpaceRobotParams params;
  params.laser_mount = laser_mount;
  params.seed = options.seed;
  params.max_attempts = options.max_attempts;
  params.trainer = options.trainer;
  params.scan_matching = options.scan_matching;
  params.compare_dead_reckoning = options.compare_dead_reckoning;
  if (options.hook != nullptr) options.hook->configure(params.trainer);
  free_space::FreeSpaceRobot context(camera, laser, robot.locomotion(), op, params);
  if (options.model) {
    auto model = freespace::FreeSpaceClassifier::fromMessage(*options.model);
    if (!model) return base::Error{"the loaded model: " + model.error()};
    context.useModel(std::move(model).value());
  }
  if (options.truth) context.setTruthSource(options.truth);
  if (options.true_pose) context.setTruePoseSource(options.true_pose);
  FreeSpaceRun run;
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
    robot.endCycle(kControlPeriodS);
    const bool frame = context.sense();
    if (context.laserFault() != faulted) {
      faulted = context.laserFault();
      machine.post(hsm::Event::of(faulted ? free_space::kHalFault : free_space::kRecovered));
      if (faulted) {
        const std::string why = "laser fault: " + context.laserFaultReason();
        if (options.log) options.log(why);
        if (options.hook != nullptr) options.hook->onLaserFault(why);
      }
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
  run.label_quality_dead_reckoning = context.labelQualityDeadReckoning();
  run.pose_error = context.poseErrors();
  run.pose_error_dead_reckoning = context.deadReckoningPoseErrors();
  run.scan_matches = context.scanMatchCounts();
  run.classifier = context.takeClassifier();
  run.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (options.hook != nullptr) options.hook->onEnd(run);
  return run;
}

}  // namespace autochroma::app
