#!/usr/bin/env python3
"""Regenerates the benchmark table of docs/benchmarks.md from build/bench/summary.json (`make bench`).

The table sits between the markers `<!-- bench-table:begin -->` and `<!-- bench-table:end -->`;
everything else in the page is left as it is. Each row is a figure of the issue's list with
its ratio against the baseline measured in the same run; a figure the summary lacks (its
program skipped or failed) says so instead of keeping a stale number.

Usage: bench_readme.py SUMMARY_JSON PAGE_MD [--check]
  PAGE_MD: the page that holds the table (`make bench` passes docs/benchmarks.md).
  --check: exit 1 if the page's table differs from what the summary gives (nothing written).
"""
import datetime
import json
import os
import pathlib
import re
import sys

BEGIN, END = "<!-- bench-table:begin -->", "<!-- bench-table:end -->"


class Missing(Exception):
    pass


def table_rows(s):
    def get(key):
        if key not in s:
            raise Missing(key)
        return s[key]

    def ns(program, bench):
        return get(f"{program}.{bench}.real_time_ns")

    def ms(program, bench):
        return ns(program, bench) / 1e6

    rows = []

    def row(label, make):
        try:
            rows.append((label, make()))
        except Missing as e:
            rows.append((label, f"not measured in this run (`{e.args[0]}` missing)"))

    # Kinematics: the closed-form chains against the reference chains and Orocos KDL.
    row("UR5 FK / Jacobian / closed-form IK (all 8), `kinematics_bench`",
        lambda: f"{ns('kinematics_bench', 'BM_FkUr5Fast'):.0f} ns "
                f"(KDL {ns('kinematics_bench', 'BM_FkKdl') / ns('kinematics_bench', 'BM_FkUr5Fast'):.1f}x slower, "
                f"PoE {ns('kinematics_bench', 'BM_FkPoe') / ns('kinematics_bench', 'BM_FkUr5Fast'):.1f}x) / "
                f"{ns('kinematics_bench', 'BM_JacobianUr5Fast'):.0f} ns "
                f"(KDL {ns('kinematics_bench', 'BM_JacobianKdl') / ns('kinematics_bench', 'BM_JacobianUr5Fast'):.1f}x) / "
                f"{ns('kinematics_bench', 'BM_IkUr5Analytic') / 1e3:.2f} us "
                f"(KDL LMA {ns('kinematics_bench', 'BM_IkKdlLma') / ns('kinematics_bench', 'BM_IkUr5Analytic'):.0f}x slower)")
    row("IRB120 FK / Jacobian / closed-form IK (all 8)",
        lambda: f"{ns('kinematics_bench', 'BM_FkIrb120Fast'):.0f} ns "
                f"(KDL {ns('kinematics_bench', 'BM_FkIrb120Kdl') / ns('kinematics_bench', 'BM_FkIrb120Fast'):.1f}x) / "
                f"{ns('kinematics_bench', 'BM_JacobianIrb120Fast'):.0f} ns "
                f"(KDL {ns('kinematics_bench', 'BM_JacobianIrb120Kdl') / ns('kinematics_bench', 'BM_JacobianIrb120Fast'):.1f}x) / "
                f"{ns('kinematics_bench', 'BM_IkIrb120Analytic') / 1e3:.2f} us "
                f"(KDL LMA {ns('kinematics_bench', 'BM_IkIrb120KdlLma') / ns('kinematics_bench', 'BM_IkIrb120Analytic'):.0f}x slower)")

    # Physics.
    for model, name in (("ur5_draw", "UR5"), ("irb120_fingerprint", "IRB120")):
        def physics(model=model):
            raw = ns("sim_bench", f"BM_RawMjStep/{model}")
            dyn = ns("sim_bench", f"BM_RawMjStepDynamicCollision/{model}")
            physics_only = ns("sim_bench", f"BM_RawMjStepPhysicsOnly/{model}")
            cycle = ns("sim_bench", f"BM_ControlCycle/{model}")
            loop = get(f"sim_bench.BM_ControlLoop/{model}.realtime_factor")
            step_s = get("scenario_runs_bench.ur5_lines_ik.physics_timestep_s")
            return (f"raw `mj_step` {raw / 1e3:.1f} us ({step_s / (raw * 1e-9):.0f}x real time at "
                    f"{step_s * 1e3:g} ms; the dynamic broadphase {dyn / raw:.2f}x slower, the physics-only "
                    f"model of headless runs {raw / physics_only:.2f}x faster); a control "
                    f"cycle / its raw steps {cycle / (raw * 0.008 / step_s):.2f}x; the control loop "
                    f"{loop:.0f}x real time")
        row(f"{name} physics (`sim_bench`)", physics)
    for scenario, name in (("ur5_lines_ik", "UR5 lines"), ("irb120_force_step", "IRB120 force step")):
        def whole_run(scenario=scenario):
            rtf = get(f"scenario_runs_bench.{scenario}.realtime_factor")
            fraction = get(f"scenario_runs_bench.{scenario}.fraction_of_raw_step")
            return (f"{rtf:.0f}x real time (median; {get(f'scenario_runs_bench.{scenario}.realtime_factor_min'):.0f}-"
                    f"{get(f'scenario_runs_bench.{scenario}.realtime_factor_max'):.0f}x), "
                    f"{fraction:.2f} of raw `mj_step`'s on the same (physics-only) model, timed beside each run")
        row(f"headless run, {name} (`testbed run --no-render`, set-up included)", whole_run)

    # Rendering.
    def render_quality():
        base = ms("render_bench", "BM_RenderUr5Cell/quality:0/min_time:2.000/real_time")
        parts = [f"models' look {base:.0f} ms ({1e3 / base:.0f} fps)"]
        for i, label in ((1, "no shadows"), (3, "no MSAA"), (5, "no reflections"),
                         (6, "1024 px shadows, no MSAA"), (7, "none of them")):
            t = ms("render_bench", f"BM_RenderUr5Cell/quality:{i}/min_time:2.000/real_time")
            parts.append(f"{label} {t:.0f} ms ({base / t:.1f}x)")
        return "; ".join(parts)
    row("one 640x480 camera, the UR5 cell (`render_bench` `BM_RenderUr5Cell`)", render_quality)

    def two_cameras():
        out = []
        for q, label in ((0, "models' look"), (7, "quick look")):
            turn = get(f"render_bench.BM_TwoCamerasInTurn/quality:{q}/min_time:6.000/real_time.camera_fps")
            par = get(f"render_bench.BM_TwoCamerasInParallel/quality:{q}/min_time:6.000/real_time.camera_fps")
            out.append(f"{label}: {turn:.0f} camera-frames/s in turn, {par:.0f} with a thread "
                       f"each ({par / turn:.2f}x)")
        return "; ".join(out)
    row("the demo's two cameras per frame, aggregate", two_cameras)
    row("the frame writer's work per frame (`BM_EncodeH264Frame`, `BM_WritePngStill`)",
        lambda: f"H.264 {ms('render_bench', 'BM_EncodeH264Frame/real_time'):.1f} ms, PNG still "
                f"{ms('render_bench', 'BM_WritePngStill/real_time'):.1f} ms (on its own thread)")
    row("process start-up, `testbed --version` (`bench/scenario_runs_bench.py`)",
        lambda: f"{get('scenario_runs_bench.startup.testbed_version_s') * 1e3:.0f} ms "
                f"(`/bin/true` {get('scenario_runs_bench.startup.true_s') * 1e3:.1f} ms; "
                f"0.37 s before `media_io/`)")
    row("`make demo`'s run (25 s of sim, two cameras at 30 fps, the quick look)",
        lambda: f"{get('scenario_runs_bench.demo.wall_s'):.1f} s wall "
                f"({get('scenario_runs_bench.demo.frames_per_s'):.0f} frames/s; "
                f"{get('scenario_runs_bench.demo.no_render_wall_s'):.2f} s without renders; "
                f"frame writer waits {get('scenario_runs_bench.demo.frame_writer_waits'):.0f})")

    # Controllers, identification, loops.
    row("force controller update, PID / impedance+RLS / LQG / MPC (`force_control_bench`)",
        lambda: " / ".join(f"{ns('force_control_bench', b) / 1e3:.3f} us" for b in
                           ("BM_Pid", "BM_ImpedanceRls", "BM_Lqg", "BM_MpcBoundsInactive"))
                + f" (MPC with active bounds {ns('force_control_bench', 'BM_MpcBoundsActive') / 1e3:.1f} us)")
    row("ARX fit N = 5000 / ARMAX PEM / order search (`sysid_bench`)",
        lambda: f"{ms('sysid_bench', 'BM_ArxFit/5000'):.2f} ms / {ms('sysid_bench', 'BM_ArmaxPemFit/5000'):.1f} ms "
                f"({ns('sysid_bench', 'BM_ArmaxPemFit/5000') / ns('sysid_bench', 'BM_ArxFit/5000'):.0f}x) / "
                f"{ms('sysid_bench', 'BM_FullOrderSearch/iterations:3') / 1e3:.2f} s")
    for rate in (125, 500):
        row(f"real-time loop at {rate} Hz against a streaming arm (`realtime_loop_bench`, mock_rt)",
            lambda rate=rate: f"deviation from the period p50 {get(f'realtime_loop_bench.{rate}hz_deviation_p50_ms'):.3f} ms, "
                              f"p99 {get(f'realtime_loop_bench.{rate}hz_deviation_p99_ms'):.3f} ms, max "
                              f"{get(f'realtime_loop_bench.{rate}hz_deviation_max_ms'):.2f} ms; "
                              f"{get(f'realtime_loop_bench.{rate}hz_missed_cycles'):.0f} missed of "
                              f"{get(f'realtime_loop_bench.{rate}hz_cycles'):.0f}")
    for key, label in (("125hz_cb3_", "125 Hz (CB3)"), ("500hz_e-series_", "500 Hz (e-Series)")):
        row(f"the ur backend against `testbed virtual ur`, {label} (`bench/ur_loop_bench.sh`)",
            lambda key=key: f"deviation p99 {get(f'ur_loop_bench.{key}deviation_p99_ms'):.3f} ms, max "
                            f"{get(f'ur_loop_bench.{key}deviation_max_ms'):.2f} ms; "
                            f"{get(f'ur_loop_bench.{key}missed_cycles'):.0f} missed of "
                            f"{get(f'ur_loop_bench.{key}cycles'):.0f}")
    row("the abb backend against `testbed virtual abb`, EGM at 250 Hz (`bench/abb_loop_bench.sh`)",
        lambda: f"deviation p99 {get('abb_loop_bench.250hz_deviation_p99_ms'):.3f} ms, max "
                f"{get('abb_loop_bench.250hz_deviation_max_ms'):.2f} ms; "
                f"{get('abb_loop_bench.250hz_missed_cycles'):.0f} missed of "
                f"{get('abb_loop_bench.250hz_cycles'):.0f}")
    return rows


def render_table(summary):
    date = datetime.date.today().isoformat()
    lines = [BEGIN,
             f"Generated by `tools/bench_readme.py` from `build/bench/summary.json` ({date}, "
             f"{os.cpu_count()} cores); every ratio is against a baseline measured in the same run.",
             "", "| figure | this run |", "| --- | --- |"]
    lines += [f"| {label} | {text} |" for label, text in table_rows(summary)]
    lines.append(END)
    return "\n".join(lines)


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    summary = json.loads(pathlib.Path(argv[1]).read_text())
    readme_path = pathlib.Path(argv[2])
    readme = readme_path.read_text()
    pattern = re.compile(re.escape(BEGIN) + ".*?" + re.escape(END), re.S)
    if not pattern.search(readme):
        print(f"bench_readme: {readme_path}: no {BEGIN} ... {END} block", file=sys.stderr)
        return 1
    table = render_table(summary)
    # Compare without the generation line, so --check does not fail on the date alone.
    strip = lambda text: re.sub(r"^Generated by .*$", "", text, flags=re.M)
    current = pattern.search(readme).group(0)
    if "--check" in argv:
        return 0 if strip(current) == strip(table) else 1
    readme_path.write_text(pattern.sub(lambda _: table, readme, count=1))
    print(f"bench_readme: {readme_path}: benchmark table rewritten from {argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
