"""towsim.Simulation: stepping, states, forces, and a controller in Python."""

import math

import numpy as np
import pytest

import towsim
from conftest import ANGLE_DEG, HELD_M, SHORT


def test_stepping_to_the_end_gives_the_run(scene_path):
    sim = towsim.Simulation(scene_path, set=SHORT)
    assert sim.t_s == 0.0 and sim.step_count == 0 and sim.scene_steps == 3000
    sim.step()
    assert sim.t_s == 0.01
    sim.step(1234)
    sim.step(3000 - 1235)
    assert sim.t_s == pytest.approx(30.0, abs=1e-12)
    got, want = sim.result(), towsim.run(scene_path, set=SHORT)
    assert got.complete and got.summary == want.summary
    for c in towsim.COLUMNS:
        np.testing.assert_array_equal(got.timeseries[c], want.timeseries[c])


def test_sample_states_and_forces_agree(scene_path):
    sim = towsim.Simulation(scene_path, set=SHORT)
    sim.step(500)
    s = sim.sample()
    assert list(s) == list(towsim.COLUMNS)
    assert np.array_equal(sim.sample_array(), [s[c] for c in towsim.COLUMNS])
    v = sim.vehicle
    assert v.position[2] == s["vehicle_z_m"]
    assert np.linalg.norm(v.orientation) == pytest.approx(1.0)
    # Pitch from the quaternion (rotation about y; nose up is negative about y, z up).
    w, x, y, z = v.orientation
    pitch = -math.degrees(2 * math.atan2(y, w))
    assert pitch == pytest.approx(s["vehicle_pitch_deg"], abs=ANGLE_DEG)
    f = sim.cable_forces()
    assert np.linalg.norm(f.on_vehicle) == pytest.approx(s["tension_vehicle_N"], rel=1e-9)
    assert np.linalg.norm(f.on_ship) == pytest.approx(s["tension_towpoint_N"], rel=1e-9)
    assert sim.ship.position.shape == (3,) and sim.weight.velocity.shape == (3,)
    assert sim.state(towsim.Body.vehicle).position[0] == v.position[0]
    assert sim.cable_nodes().shape == (0, 2)  # the catenary has no nodes
    assert sim.cable_nodes3().shape == (0, 3)


def test_kick_changes_the_body_velocity_and_keeps_planar_bodies_planar(scene_path):
    six = towsim.Simulation(scene_path, set={**SHORT, "simulation.motion": "6dof"})
    six.step(100)
    before = six.vehicle.angular_velocity.copy()
    six.kick(towsim.Body.vehicle, dw=[0.0, 0.0, 0.02])
    # To the state's rounding: exact in double; single-precision Bullet keeps 0.02 rad/s to
    # eps = 1.2e-7 of it (measured 4.5e-10).
    tol = 1e-15 if towsim.BULLET_DOUBLE else 1e-8
    assert six.vehicle.angular_velocity[2] == pytest.approx(before[2] + 0.02, abs=tol)
    six.step(100)
    assert abs(six.sample()["vehicle_yaw_deg"]) > 0.1  # it turned
    planar = towsim.Simulation(scene_path, set=SHORT)
    planar.kick(towsim.Body.vehicle, dv=[0.0, 1.0, 0.0], dw=[0.0, 0.0, 0.02])
    assert planar.vehicle.velocity[1] == 0.0 and planar.vehicle.angular_velocity[2] == 0.0
    with pytest.raises(ValueError):
        six.kick(towsim.Body.ship, dv=[math.nan, 0.0, 0.0])


def test_lumped_cable_nodes(scene_path):
    sim = towsim.Simulation(scene_path, set={**SHORT, "cable.model": "lumped"})
    sim.step(10)
    nodes = sim.cable_nodes()
    assert nodes.shape == (21, 2)
    assert nodes[-1, 0] == 0.0  # x relative to the towing point, as cable_nodes.csv
    # In 3-D: the same x and z, and y = 0 exactly in the planar model.
    nodes3 = sim.cable_nodes3()
    assert nodes3.shape == (21, 3)
    assert (nodes3[:, [0, 2]] == nodes).all() and (nodes3[:, 1] == 0.0).all()


def test_lumped_cable_nodes_in_6dof_have_the_csv_y(scene_path, tmp_path):
    # A 6-DOF run with the waves abeam: the cable's nodes leave the x-z plane, and
    # cable_nodes3() at the run's end gives them as the 6-DOF cable_nodes.csv's last row holds
    # them (t_s, then x, y, z of each node from node 0 at the vehicle, relative to the towing
    # point; the CSV prints 9 significant digits).
    over = {**SHORT, "simulation.duration": 2, "cable.model": "lumped",
            "simulation.motion": "6dof", "waves.heading_deg": 90, "waves.ramp_time": 1}
    sim = towsim.Simulation(scene_path, set=over)
    sim.step(sim.scene_steps)
    nodes3 = sim.cable_nodes3()
    assert nodes3.shape == (21, 3)
    assert np.abs(nodes3[:, 1]).max() > 1e-6  # the beam sea sways the cable
    assert (sim.cable_nodes() == nodes3[:, [0, 2]]).all()
    towsim.run(scene_path, set=over, out=tmp_path)
    last = np.loadtxt(tmp_path / "cable_nodes.csv", delimiter=",", skiprows=1)[-1]
    assert last[0] == pytest.approx(2.0)
    np.testing.assert_allclose(last[1:].reshape(-1, 3), nodes3, rtol=1e-8, atol=1e-9)


def test_weight_command_needs_external_mode(scene_path):
    sim = towsim.Simulation(scene_path, set=SHORT)
    with pytest.raises(RuntimeError, match="controller.mode"):
        sim.set_weight_command(0.1)
    ext = towsim.Simulation(scene_path, set={**SHORT, "controller.mode": "external"})
    with pytest.raises(ValueError):
        ext.set_weight_command(float("nan"))
    with pytest.raises(ValueError):
        ext.step(-1)


def test_external_command_moves_the_weight_within_its_limits(scene_path):
    sim = towsim.Simulation(scene_path, set={**SHORT, "controller.mode": "external"})
    sim.set_weight_command(0.15)
    sim.step(400)  # to t = 4 s: before the first target the weight is held at 0
    assert sim.sample()["weight_pos_m"] == pytest.approx(0.0, abs=HELD_M)
    sim.step(200)  # control from t = 5 s: 1 s at 0.15 m/s aft
    s = sim.sample()
    assert s["weight_command_mps"] == pytest.approx(0.15)
    assert s["weight_pos_m"] == pytest.approx(0.15, abs=0.01)
    sim.set_weight_command(5.0)  # beyond the speed limit: clipped to 0.2 m/s
    sim.step(10)
    assert sim.sample()["weight_command_mps"] == pytest.approx(0.2)


def test_numerical_trouble_raises_simulation_error(scene_path):
    sim = towsim.Simulation(scene_path, set={**SHORT, "simulation.dt": 0.1,
                                             "controller.period": 0.1})
    with pytest.raises(towsim.SimulationError, match="simulation.dt"):
        sim.step(300)
    assert not sim.ok and "simulation.dt" in sim.failure
    with pytest.raises(towsim.SimulationError):
        sim.step()  # the world stays failed
    assert not sim.result().complete
