"""The built-in PID of eq. (10), written in Python, driving the weight through
towsim.DepthControlEnv, against `towsim run` with the PID inside (docs/python.md).

    python3 examples/python/pid_through_env.py [SCENE] [--set key=value ...]

The environment's actions are in m/s here (action_scale=1), so the command is the PID's value
to the last bit, and the drive applies it at the same instant and within the same limits as the
built-in PID's: the two runs are the same run, every column and summary figure to the bit
except weight_command_mps, whose row in an external run shows the command in force (set before
the last step) rather than the one just computed (tests/python/test_env.py).
"""

import argparse
import sys
from pathlib import Path

import towsim


class DepthPid:
    """Eq. (10) as engine/pid.h has it by default (no anti-windup, derivative on the error, the
    setpoint steps): v_n = Kp e_n + Ki Σ e_i + Kd (e_n − e_{n−1}), e = z − z_target, e_{−1} = e_0.
    The drive applies the speed and travel limits and the soft limit to the command."""

    def __init__(self, kp, ki, kd):
        self.kp, self.ki, self.kd = kp, ki, kd
        self.error_sum, self.previous = 0.0, None

    def update(self, z, z_target):
        e = z - z_target
        if self.previous is None:
            self.previous = e
        self.error_sum += e
        v = self.kp * e + self.ki * self.error_sum + self.kd * (e - self.previous)
        self.previous = e
        return v


def run_pid_episode(scene, set=None):
    """Runs the scene through the environment with the Python PID; returns the episode's
    towsim.RunResult."""
    env = towsim.DepthControlEnv(scene, set=set, action_scale=1.0)
    pid = DepthPid(*env.scene.controller_gains)
    obs, info = env.reset()
    done = False
    while not done:
        # The sensor's reading and the target the command will meet.
        command = pid.update(info["sample"]["measured_z_m"], info["target_z_m"])
        obs, reward, terminated, truncated, info = env.step(command)
        done = terminated or truncated
    return env.result()


def main(argv=None):
    default = Path(__file__).resolve().parents[2] / "scenes" / "paper_head_waves.yaml"
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", nargs="?", default=str(default))
    ap.add_argument("--set", action="append", default=[], help="key.path=value (repeatable)")
    args = ap.parse_args(argv)
    python_pid = run_pid_episode(args.scene, set=args.set)
    builtin = towsim.run(args.scene, set=args.set)
    print(f"{'stage':10} {'mean z, Python PID':>20} {'mean z, built-in':>18} "
          f"{'max dev %, Python':>18} {'built-in':>9}")
    for a, b in zip(python_pid.summary["stages"], builtin.summary["stages"]):
        dev_a, dev_b = a.get("deviation_max_pct"), b.get("deviation_max_pct")
        dev = f"{dev_a:18.3f} {dev_b:9.3f}" if dev_a is not None else ""
        print(f"{a['name']:10} {a['vehicle_z_m']['mean']:20.4f} "
              f"{b['vehicle_z_m']['mean']:18.4f} {dev}")
    return 0 if python_pid.complete and builtin.complete else 1


if __name__ == "__main__":
    sys.exit(main())
