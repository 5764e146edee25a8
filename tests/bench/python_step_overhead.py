"""The Python module's call overhead per Simulation.step() (issue 17: at most 2 us).

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_step_overhead.py [--steps N]

Steps the reference scene N times with one step() call each, and N times inside one step(N)
call (the same steps, in C++ alone, from the same state: both start from a fresh world). The
overhead is the difference per step. Repeated; the minimum of each is taken (the machine's
noise only adds). Also times sample() and set_weight_command(), which a controller calls
every control period.
"""

import argparse
import time
from pathlib import Path

import towsim

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "paper_head_waves.yaml"


def one_call_per_step(scene, n):
    sim = towsim.Simulation(scene)
    step = sim.step
    t0 = time.perf_counter()
    for _ in range(n):
        step()
    return (time.perf_counter() - t0) / n


def one_call(scene, n):
    sim = towsim.Simulation(scene)
    t0 = time.perf_counter()
    sim.step(n)
    return (time.perf_counter() - t0) / n


def per_call(fn, n=20000):
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    scene = towsim.Scene.load(SCENE, set={"controller.mode": "external"})
    scene.validate()  # the model, built once, outside the timing
    each, inside = [], []
    for _ in range(args.repeat):
        each.append(one_call_per_step(scene, args.steps))
        inside.append(one_call(scene, args.steps))
    t_each, t_inside = min(each), min(inside)
    sim = towsim.Simulation(scene)
    sample = min(per_call(sim.sample) for _ in range(3))
    sample_array = min(per_call(sim.sample_array) for _ in range(3))
    command = min(per_call(lambda: sim.set_weight_command(0.1)) for _ in range(3))
    step0 = min(per_call(lambda: sim.step(0)) for _ in range(3))
    print(f"steps per measurement: {args.steps}, repeats: {args.repeat} (minimum taken)")
    print(f"step() once per step:  {t_each * 1e6:8.2f} us/step")
    print(f"step(n), n = {args.steps}:   {t_inside * 1e6:8.2f} us/step")
    print(f"overhead per step():   {(t_each - t_inside) * 1e6:8.2f} us")
    print(f"step(0) call:          {step0 * 1e6:8.2f} us")
    print(f"sample() (dict):       {sample * 1e6:8.2f} us")
    print(f"sample_array():        {sample_array * 1e6:8.2f} us")
    print(f"set_weight_command():  {command * 1e6:8.2f} us (lambda included)")


if __name__ == "__main__":
    main()
