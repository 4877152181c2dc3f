#include "app/learning_run.hpp"

#include <sys/resource.h>

#include <chrono>

#include "app/timed_camera.hpp"
#include "color_learning/color_learning_machine.hpp"
#include "color_learning/runner.hpp"
#include "hal/clock.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

// Reports leaf changes of the machine with the colour and the progress.
class StatePrinter final : public hsm::Observer {
 public:
  StatePrinter(const color_learning::Machine& machine, const color_learning::RobotContext& ctx,
               const planning::WorldModel& world, const hal::Clock& clock,
               const std::function<void(const StateChange&)>& sink)
      : machine_(machine), ctx_(ctx), world_(world), clock_(clock), sink_(sink) {}

  void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId /*event*/) override {
    if (from == to || !sink_) return;
    StateChange change;
    change.sim_time_s = static_cast<double>(clock_.nowUs()) * 1e-6;
    change.path = machine_.activePath();
    const int c = ctx_.currentColor();
    if (c >= 0) change.color = world_.colors[static_cast<size_t>(c)];
    change.total = static_cast<int>(world_.colors.size());
    for (int i = 0; i < change.total; ++i)
      change.learnt += ctx_.learnt(i) ? 1 : 0;
    sink_(change);
  }

 private:
  const color_learning::Machine& machine_;
  const color_learning::RobotContext& ctx_;
  const planning::WorldModel& world_;
  const hal::Clock& clock_;
  const std::function<void(const StateChange&)>& sink_;
};

// The machine has one observer slot: this passes every call on to two.
class ObserverFanOut final : public hsm::Observer {
 public:
  ObserverFanOut(hsm::Observer* first, hsm::Observer* second) : first_(first), second_(second) {}
  void onEntry(hsm::StateId s) override {
    each([&](hsm::Observer& o) { o.onEntry(s); });
  }
  void onExit(hsm::StateId s) override {
    each([&](hsm::Observer& o) { o.onExit(s); });
  }
  void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId e) override {
    each([&](hsm::Observer& o) { o.onTransition(from, to, e); });
  }
  void onUnhandled(hsm::StateId s, hsm::EventId e) override {
    each([&](hsm::Observer& o) { o.onUnhandled(s, e); });
  }
  void onDropped(hsm::EventId e) override {
    each([&](hsm::Observer& o) { o.onDropped(e); });
  }

 private:
  template <typename F>
  void each(F&& f) {
    if (first_ != nullptr) f(*first_);
    if (second_ != nullptr) f(*second_);
  }
  hsm::Observer* first_;
  hsm::Observer* second_;
};

// Turns the context's map-health figures into HealthChange calls: each
// colour's state as it changes, each relearning as it begins.
class HealthWatch {
 public:
  HealthWatch(const color_learning::RobotContext& ctx, const planning::WorldModel& world,
              const std::function<void(const HealthChange&)>& sink)
      : ctx_(ctx), world_(world), sink_(sink), states_(world.colors.size()) {}

  void step(double now_s) {
    if (!sink_) return;
    const learning::MapHealthReport& report = ctx_.mapHealth();
    for (size_t c = 0; c < report.colors.size() && c < states_.size(); ++c) {
      const learning::ColorHealth& h = report.colors[c];
      if (h.state == states_[c]) continue;
      HealthChange change{now_s, world_.colors[c], states_[c], h.state, h.share, h.baseline_share};
      states_[c] = h.state;
      sink_(change);
    }
    if (ctx_.relearnCount() == relearns_) return;
    relearns_ = ctx_.relearnCount();
    const auto& r = ctx_.lastRelearning();
    HealthChange change;
    change.sim_time_s = now_s;
    change.relearning = true;
    change.global = r.global;
    change.by_operator = r.by_operator;
    change.retry = r.retry;
    for (int c : r.colors)
      change.color += (change.color.empty() ? "" : ", ") + world_.colors[static_cast<size_t>(c)];
    sink_(change);
  }

 private:
  const color_learning::RobotContext& ctx_;
  const planning::WorldModel& world_;
  const std::function<void(const HealthChange&)>& sink_;
  std::vector<learning::ColorHealthState> states_;
  int relearns_ = 0;
};

}  // namespace

color_learning::ColorLearningParams learningParams(const world::World& world,
                                                   learning::ModelPolicy policy) {
  color_learning::ColorLearningParams params;
  params.learner.policy = policy;
  params.view.camera_height_m = planning::cameraHeight(world);
  // Localisation during learning tracks a known start pose: half the default
  // particles keep it (the localisation test measures the same filter at 500)
  // and the run at more than 10x real time.
  params.filter.count = 500;
  return params;
}

base::Expected<RunResult> runLearning(hal::RobotHal& robot, const planning::WorldModel& model,
                                      const hal::Pose2D& start,
                                      const color_learning::ColorLearningParams& defaults,
                                      const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (robot.camera() == nullptr)
    return base::Error{"this robot has no camera to learn colours with"};
  TimedCamera camera(*robot.camera());
  hal::Locomotion& legs = robot.locomotion();
  const hal::Clock& clock = robot.clock();

  RunResult result;
  result.map = std::make_unique<vision::ColorMap>(vision::Quantizer{}, model.colors);
  color_learning::ColorLearningParams params = defaults;
  if (options.operate) params.operating.enabled = true;
  planning::PlannerWeights weights;
  if (options.hook != nullptr) options.hook->configure(params, weights);
  color_learning::RobotContext ctx(model, weights, params, camera, legs, clock, *result.map, start,
                                   options.seed * 3 + 3);
  if (auto restored = ctx.restore(options.restored); !restored)
    return base::Error{restored.error()};
  if (options.plan_from) ctx.planNextColorFrom(*options.plan_from);
  color_learning::Machine machine(color_learning::states(), color_learning::transitions(),
                                  color_learning::eventNames(), color_learning::kIdle, ctx, clock);
  StatePrinter printer(machine, ctx, model, clock, options.on_state_change);
  ObserverFanOut observers(&printer, options.hook ? options.hook->observer() : nullptr);
  machine.setObserver(&observers);
  const double period_s = 1.0 / camera.intrinsics().frame_rate_hz;
  WorkHistogram timing(period_s);
  if (options.hook != nullptr)
    options.hook->onRunStart(RunScope{machine, ctx, clock, *result.map, model, timing, &legs});
  machine.start();
  machine.dispatch(hsm::Event::of(color_learning::kStart));
  color_learning::Runner runner(machine, ctx, camera, legs);
  HealthWatch health(ctx, model, options.on_health_change);

  // The limit is on time since the run began: a real robot's clock need not
  // start at 0.
  const int64_t run_start_us = clock.nowUs();
  const auto stopRequested = [&options] {
    return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
  };
  bool joints_faulted = false;
  while (!stopRequested()) {
    const auto cycle_start = std::chrono::steady_clock::now();
    if (!runner.step()) break;
    // Each fault once, as it begins, with what the joints' backend says.
    const bool faulted = legs.status() == hal::JointStatus::kFault;
    if (faulted && !joints_faulted) {
      result.joint_faults.push_back(
          {static_cast<double>(clock.nowUs() - run_start_us) * 1e-6, legs.faultReason()});
    }
    joints_faulted = faulted;
    if (result.learning_done_s < 0 && machine.isIn(color_learning::kOperating))
      result.learning_done_s = static_cast<double>(clock.nowUs() - run_start_us) * 1e-6;
    ++result.frames;
    health.step(static_cast<double>(clock.nowUs()) * 1e-6);
    if (options.on_frame) {
      const std::string path = machine.activePath();
      options.on_frame(
          FrameTrace{static_cast<double>(clock.nowUs()) * 1e-6, path, ctx, *result.map});
    }
    if (options.hook != nullptr) options.hook->onStep();
    const double cycle_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - cycle_start)
            .count();
    timing.add(cycle_us - camera.takeGrabUs());
    timing.dropped(camera.takeMissing());
    if (options.watchdog) options.watchdog();
    if (static_cast<double>(clock.nowUs() - run_start_us) * 1e-6 >= options.max_sim_time_s) break;
    robot.endCycle(period_s);
  }
  if (stopRequested()) {
    // Motion first: nothing may keep walking while the state is saved.
    legs.stop();
    result.interrupted = true;
  }
  machine.setObserver(nullptr);

  result.finished =
      (runner.finished() && machine.isIn(color_learning::kDone)) || result.learning_done_s >= 0;
  result.sim_time_s = static_cast<double>(clock.nowUs() - run_start_us) * 1e-6;
  result.models = ctx.models();
  for (size_t c = 0; c < model.colors.size(); ++c) {
    const int i = static_cast<int>(c);
    const color_learning::ColorRecord& r = ctx.record(i);
    ColorOutcome o;
    o.name = model.colors[c];
    o.valid = ctx.learnt(i);
    o.model = o.valid ? std::string(vision::kindName(result.models[c])) : "none";
    o.p_value = r.p_value;
    o.samples = r.samples;
    o.attempts = r.attempts;
    o.storage_bytes = o.valid ? vision::storageBytes(result.models[c]) : 0;
    o.learnt_at_s = r.learnt_at_s;
    result.colors.push_back(o);
  }
  result.believed_pose = ctx.pose();
  result.timing = timing.summary();
  result.peak_rss_kib = peakRssKib();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (options.hook != nullptr) options.hook->onRunEnd(result);
  return result;
}

int64_t peakRssKib() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<int64_t>(usage.ru_maxrss);  // KiB on Linux
}

bool planningSuccess(const world::World& world, const RunResult& run) {
  if (!run.finished) return false;
  for (const std::string& c : world.localization_colors()) {
    for (const ColorOutcome& o : run.colors) {
      if (o.name == c && !o.valid) return false;
    }
  }
  return true;
}

}  // namespace autochroma::app
