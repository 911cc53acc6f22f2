#include "tasks/pose_tasks.h"

#include <fmt/format.h>

#include "scenario/scenario_error.h"
#include "tasks/drawing_outputs.h"
#include "tasks/image_plan.h"
#include "tasks/ink_metrics.h"
#include "tasks/pose_task_metrics.h"
#include "tasks/teach.h"
#include "tasks/tracker_factory.h"

namespace testbed::tasks {

using scenario::ScenarioError;

namespace {

// The drawing tasks belong to the UR5 drawing cell.
void check_drawing_cell(const scenario::LoadedScenario& loaded, const char* task) {
  if (loaded.scenario.cell != "ur5_draw") {
    throw ScenarioError(loaded.sources.where("task.type"), "task.type",
                        fmt::format("{} is the UR5 drawing task (cell: ur5_draw)", task));
  }
}

// A planner's std::invalid_argument as the ScenarioError of the section it came from.
template <typename Planner>
TaskPlan planned(const TaskSetup& setup, const std::string& section, Planner planner) {
  try {
    return TaskPlan{planner(), {}, {}};
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(setup.loaded.sources.where(section), section, e.what());
  }
}

std::string describe_plan(const scenario::Scenario& s, const TaskPlan& plan) {
  return fmt::format("{} cell, {} task, {} phases, about {:.1f} s of motion", s.cell, s.task.type,
                     plan.motion.phases.size(), plan.motion.expected_duration_s);
}

TaskPlan plan_hold(const TaskSetup& setup) {
  return planned(setup, "task.type",
                 [&] { return tasks::plan_hold(setup.scenario(), setup.home_q_rad); });
}

TaskPlan plan_square(const TaskSetup& setup) {
  return planned(setup, "task.square", [&] {
    return plan_draw_square(setup.scenario(), setup.robot, setup.tool, setup.home_q_rad);
  });
}

TaskPlan plan_lines(const TaskSetup& setup) {
  check_drawing_cell(setup.loaded, "parallel_lines");
  return planned(setup, "task.lines", [&] {
    return plan_parallel_lines(setup.scenario(), setup.robot, setup.tool, setup.home_q_rad);
  });
}

// draw_image: the image file (absolute, or relative to the scenario file) and its plan. Errors
// name the key at fault: the file for what is wrong with the picture, the placement otherwise.
TaskPlan plan_image(const TaskSetup& setup) {
  const scenario::Scenario& s = setup.scenario();
  const auto& src = setup.loaded.sources;
  const scenario::ImageConfig& cfg = s.task.image;
  if (s.cell != "ur5_draw") {
    throw ScenarioError(src.where("task.type"), "task.type",
                        "draw_image is a UR5 drawing task (cell: ur5_draw)");
  }
  if (cfg.path.empty()) {
    throw ScenarioError(src.where("task.image"), "task.image.path",
                        "draw_image needs the image to draw (task.image.path: a PNG, JPEG or BMP)");
  }
  const std::filesystem::path given(cfg.path);
  const std::filesystem::path file =
      given.is_absolute() ? given : setup.loaded.file.parent_path() / given;
  try {
    return TaskPlan{plan_draw_image(s, setup.robot, setup.tool, setup.home_q_rad, file),
                    {},
                    {"strokes.svg", "image.png"}};
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string key = what.find("leaves the") != std::string::npos ? "task.image.width_m"
                            : what.find("reach") != std::string::npos
                                ? "task.image.center_on_paper_m"
                                : "task.image.path";
    throw ScenarioError(src.where(key), key, what);
  }
}

void check_lines_rig(const TaskSetup& setup, hal::Rig& rig) {
  const scenario::Scenario& s = setup.scenario();
  if (s.task.lines.teach_in_freedrive && !rig.arm().supports_freedrive()) {
    throw ScenarioError(setup.loaded.sources.where("task.lines.teach_in_freedrive"),
                        "task.lines.teach_in_freedrive",
                        fmt::format("the arm's backend '{}' has no freedrive; give the taught "
                                    "points (start_on_paper_m/end_on_paper_m or "
                                    "start_q_rad/end_q_rad)",
                                    s.devices.arm.backend));
  }
}

// On hardware with teach_in_freedrive: the teach-point protocol on the rig (the user moves the
// arm and presses Enter twice), then the lines planned from the taught configurations with a
// lift first.
std::optional<BeforeRunFailure> teach_lines(hal::Rig& rig, const TaskSetup& setup, TaskPlan& plan,
                                            const OperatorInput& input) {
  const scenario::Scenario& s = setup.scenario();
  if (!s.task.lines.teach_in_freedrive) return std::nullopt;
  std::ostream null_stream(nullptr);
  const TeachResult taught = teach_two_points(
      rig, input.confirmed ? input.confirmed : std::function<bool()>([] { return false; }),
      input.prompts ? *input.prompts : null_stream);
  if (!taught.result) {
    rig.stop();
    return BeforeRunFailure{taught.result.kind == hal::ErrorKind::refused, taught.result.message};
  }
  scenario::Scenario with_points = s;
  const auto& a = taught.taught.start_q_rad;
  const auto& b = taught.taught.end_q_rad;
  with_points.task.lines.start_q_rad.assign(a.data(), a.data() + a.size());
  with_points.task.lines.end_q_rad.assign(b.data(), b.data() + b.size());
  try {
    plan.motion = plan_parallel_lines(with_points, setup.robot, setup.tool, setup.home_q_rad);
  } catch (const std::invalid_argument& e) {
    rig.stop();
    return BeforeRunFailure{true, fmt::format("the taught points: {}", e.what())};
  }
  prepend_lift(plan.motion, setup.robot, setup.tool, b, s.task.lines.lift_m,
               s.task.lines.travel_speed_m_s);
  return std::nullopt;
}

// The motion plan on the rig, the tracking, the ink; `check_contact`: a drawing must touch the
// paper at every pen-down, near where the paper should be.
TaskResult run_motion(TaskRun& r, bool check_contact) {
  const scenario::Scenario& s = r.setup.scenario();
  const bool drawing = s.cell == "ur5_draw";
  const SafetyMonitor safety(s.safety, r.setup.robot, drawing ? s.paper.center_m[2] : -1e9,
                             s.tool.travel_m);
  std::optional<ContactCheck> contact;
  if (drawing && check_contact) {
    contact = ContactCheck{s.paper.center_m[2], r.ink.contact_threshold_N(),
                           s.safety.contact_height_tolerance_m};
  }
  TaskResult result;
  const std::unique_ptr<CyclePlan> plan = make_motion_plan_run(
      r.setup.robot, r.setup.tool, make_pose_tracker(s, r.setup.robot, r.setup.tool), r.plan.motion,
      &r.ink, contact, result.run);
  LoopStats loop;
  try {
    result.outcome =
        run_plan(r.rig, r.setup.robot, r.setup.tool.X_tool0_tip, safety, *plan, r.options, loop);
  } catch (const std::exception& e) {
    // Anything unexpected (a renderer failure, a full disk) still ends with a safe stop.
    r.rig.stop();
    result.outcome = {RunStatus::hardware_fault, e.what(), r.rig.clock().time_s(), {}};
  }
  result.loop = loop;
  const InkMetrics ink = measure_ink(r.ink);
  nlohmann::json& j = result.sections;
  j["tracking"] = tracking_json(result.run);
  j["tracking"]["pen_downs_checked"] = result.run.pen_downs_checked;
  j["tracking"]["contact_height_error_max_mm"] = result.run.contact_height_error_max_m * 1e3;
  j["force"] = force_json(result.run);
  j["ink"] = ink_json(ink);
  if (r.plan.motion.lines) {
    try {
      j["lines"] =
          lines_json(measure_two_lines(r.ink.strokes_on_paper(), r.plan.motion.lines->taught_start,
                                       r.plan.motion.lines->taught_end),
                     *r.plan.motion.lines);
    } catch (const std::invalid_argument& e) {
      j["lines"] = {{"error", e.what()}};  // e.g. a run stopped before line 2
    }
  }
  if (r.plan.motion.image) {
    j["drawing"] =
        make_drawing_json(*r.plan.motion.image, r.ink.strokes_on_paper(), result.run.phases);
  }
  return result;
}

TaskResult run_hold(TaskRun& r) { return run_motion(r, false); }
TaskResult run_drawing(TaskRun& r) { return run_motion(r, true); }

// draw_square: the drawing, and the square measured from its ink.
TaskResult run_square(TaskRun& r) {
  TaskResult result = run_motion(r, true);
  const InkMetrics ink = measure_ink(r.ink);
  if (ink.samples > 0)
    result.sections["square"] = square_json(r.setup.scenario().task.square.side_m, ink);
  return result;
}

void write_image_outputs(const TaskRun& r, double pen_width_m) {
  write_drawing_files(r.out_dir, *r.plan.motion.image, r.ink.paper_geometry(), pen_width_m);
}

}  // namespace

const TaskRow kHoldTask{"hold",    false,        no_fingerprint_sensors, no_check,
                        plan_hold, no_rig_check, describe_plan,          nullptr,
                        run_hold,  no_outputs};
const TaskRow kDrawSquareTask{"draw_square", true,         no_fingerprint_sensors, no_check,
                              plan_square,   no_rig_check, describe_plan,          nullptr,
                              run_square,    no_outputs};
const TaskRow kParallelLinesTask{"parallel_lines", true,        no_fingerprint_sensors,
                                 no_check,         plan_lines,  check_lines_rig,
                                 describe_plan,    teach_lines, run_drawing,
                                 no_outputs};
const TaskRow kDrawImageTask{"draw_image",       true,       no_fingerprint_sensors,
                             no_check,           plan_image, no_rig_check,
                             describe_plan,      nullptr,    run_drawing,
                             write_image_outputs};

}  // namespace testbed::tasks
