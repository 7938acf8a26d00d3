#include "step_hooks.h"
#include "plucker/base/steady_clock.h"

#include <nanobind/stl/string.h>

#include <chrono>

namespace plucker::python {

namespace {

constexpr double kForwardInterval = 0.1;  // s between two forwarded updates of one stage

}  // namespace

struct StepHooks::State {
  nb::object progress;                      // a callable; plucker._progress.StepLogger when the caller gave None
  nb::object on_stage;                      // a callable or None
  bool logger = false;                      // `progress` is plucker's own logger (it has finish())
  std::string step;                         // the function, for the logger: "refine"
  std::unique_ptr<nb::python_error> error;  // the first exception a callable raised
  // Throttling, touched by the step's thread only. `pending` is an update not forwarded yet, sent before
  // the next stage's first one (or by Finish), so that every stage's last state is seen.
  std::string stage;
  double forwarded_at = 0.0;
  bool pending = false;
  int pending_done = 0, pending_total = 0;

  // Calls `call` with the GIL unless a callable has raised; keeps what it raises.
  template <typename Call>
  void WithGil(const Call& call) {
    if (error) return;
    nb::gil_scoped_acquire gil;
    if (error) return;
    try {
      call();
      if (PyErr_CheckSignals() != 0) throw nb::python_error();  // Ctrl-C while the step runs
    } catch (nb::python_error& raised) {
      error = std::make_unique<nb::python_error>(std::move(raised));
    }
  }
  void Forward(const std::string& name, int done, int total) {
    WithGil([&] { progress(name, done, total); });
    forwarded_at = SteadySeconds();
    pending = false;
  }
  void Update(const std::string& name, int done, int total) {
    if (name != stage) {
      if (pending) Forward(stage, pending_done, pending_total);
      stage = name;
      Forward(name, done, total);
      return;
    }
    if (done >= total || SteadySeconds() - forwarded_at >= kForwardInterval) return Forward(name, done, total);
    pending = true;
    pending_done = done;
    pending_total = total;
  }
};

StepHooks::StepHooks(const char* step, nb::object progress, nb::object on_stage) : state_(new State) {
  if (progress.is_none()) {
    state_->progress = nb::module_::import_("plucker._progress").attr("StepLogger")(step);
    state_->logger = true;
  } else {
    state_->progress = std::move(progress);
  }
  state_->on_stage = std::move(on_stage);
  state_->step = step;
}

StepHooks::~StepHooks() {
  // Python references are dropped with the GIL (the destructor runs where the hooks were made).
  state_.reset();
}

steps::StageProgress StepHooks::Progress() {
  State* state = state_.get();
  return [state](const std::string& stage, int done, int total) { state->Update(stage, done, total); };
}

steps::StageSnapshot StepHooks::Snapshot() {
  if (state_->on_stage.is_none()) return {};
  State* state = state_.get();
  return [state](const std::string& stage, const colmap::Reconstruction& model) {
    state->WithGil([&] { state->on_stage(stage, nb::cast(colmap::Reconstruction(model), nb::rv_policy::move)); });
  };
}

void StepHooks::Stage(const std::string& stage, const colmap::Reconstruction& model) {
  if (state_->on_stage.is_none() || state_->error) return;
  state_->on_stage(stage, nb::cast(colmap::Reconstruction(model), nb::rv_policy::move));
}

void StepHooks::Finish(const std::string& summary) {
  State& state = *state_;
  if (state.pending) state.Forward(state.stage, state.pending_done, state.pending_total);
  if (state.error) {
    std::unique_ptr<nb::python_error> error = std::move(state.error);
    throw nb::python_error(*error);
  }
  if (state.logger) {
    state.progress.attr("finish")(summary);
  } else if (!summary.empty()) {
    nb::module_::import_("plucker._progress").attr("log_summary")(state.step, summary);
  }
}

}  // namespace plucker::python
