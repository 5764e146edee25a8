"""A PD depth controller written in Python drives the shifting weight through
towsim.Simulation (controller.mode: external), against the built-in PID of eq. (10).

    python3 examples/python/pd_controller.py [--kp -0.06] [--kd -6]

Each control period (controller.period) the controller reads the sensor's depth and the
vehicle's vertical velocity and commands the weight's speed; the drive applies the same speed,
travel and soft limits as it does to the PID. Without an integral term the PD leaves a steady
offset (about 1 m at the default gains): holding a depth needs the weight off centre, and only
a depth error keeps it there. The table shows that against the PID.
"""

import argparse
from pathlib import Path

import towsim

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "paper_head_waves.yaml"


def target_at(schedule, t):
    z = None
    for te, ze in schedule:
        if te <= t + 1e-9:
            z = ze
    return z


def run_pd(scene, kp, kd):
    """kp [m/s per m] on the depth error, kd [m/s per m/s] on the vertical velocity."""
    sim = towsim.Simulation(scene.with_set({"controller.mode": "external"}))
    per_control = round(scene.controller_period / scene.dt)
    while sim.step_count < sim.scene_steps:
        # The command is applied at the end of the next step, against that time's target.
        target = target_at(scene.schedule, sim.t_s + scene.dt)
        if target is not None:
            s = sim.sample()
            sim.set_weight_command(kp * (s["measured_z_m"] - target) + kd * sim.vehicle.velocity[2])
        sim.step(per_control)
    return sim.result()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kp", type=float, default=-0.06)
    ap.add_argument("--kd", type=float, default=-6.0)
    ap.add_argument("--set", action="append", default=[], help="key.path=value (repeatable)")
    args = ap.parse_args()
    scene = towsim.Scene.load(SCENE, set=args.set)
    pd = run_pd(scene, args.kp, args.kd)
    pid = towsim.run(scene)
    print(f"{'stage':8} {'PD mean z':>10} {'PD max dev %':>13} {'PID mean z':>11} "
          f"{'PID max dev %':>14}")
    for a, b in zip(pd.summary["stages"], pid.summary["stages"]):
        if a["target_z_m"] is None:
            continue
        print(f"{a['name']:8} {a['vehicle_z_m']['mean']:10.3f} {a['deviation_max_pct']:13.2f} "
              f"{b['vehicle_z_m']['mean']:11.3f} {b['deviation_max_pct']:14.2f}")
    print(f"IAE [m s]: PD {towsim.metrics(scene, pd)['iae_ms']:.2f}, "
          f"PID {towsim.metrics(scene, pid)['iae_ms']:.2f}")


if __name__ == "__main__":
    main()
