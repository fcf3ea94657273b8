"""tdem.Simulation: stepping in pieces, views over tdem's arrays, checkpoints, contacts."""

import gc

import numpy as np
import pytest

import tdem
from conftest import FALLING_BED

STATE = ("position", "velocity", "angular_velocity", "temperature")

COUPLED_HEAT = FALLING_BED + """[heat]
coupled = true
every_n_steps = 1
"""


def falling(text=FALLING_BED):
    return tdem.Simulation(tdem.Case.from_toml(text), threads=1)


def state(sim):
    return {name: sim.particles.by_id(name) for name in STATE}


def assert_same_bits(a, b):
    for name in STATE:
        assert a[name].tobytes() == b[name].tobytes(), name


def test_stepping_in_pieces_gives_the_same_bits_as_one_call():
    pieces, whole = falling(), falling()
    for _ in range(100):
        pieces.step(1)
    whole.step(100)
    assert pieces.step_count == whole.step_count == 100
    assert pieces.time == whole.time
    assert_same_bits(state(pieces), state(whole))


def test_a_velocity_written_is_what_the_next_step_drifts_with():
    sim = falling()
    v = sim.particles.velocity
    v[:] = (0.0, 0.0, 1.0)
    z = sim.particles.position[:, 2].copy()
    sim.step(1)
    # Free spheres (none touches yet): v += dt/2 g, then z += dt v, in tdem's order of operations.
    half_dt = 0.5 * sim.dt
    expected = z + (1.0 + (0.0 + -9.81) * half_dt) * sim.dt
    assert np.array_equal(sim.particles.position[:, 2], expected)


def test_a_temperature_and_source_written_are_what_the_next_heat_step_reads():
    sim = falling(COUPLED_HEAT)
    p = sim.particles
    p.temperature[:] = 350.0
    p.heat_source[:] = 1e-3
    sim.step(1)
    touching = set(sim.contacts()["i"]) | set(sim.contacts()["j"])
    free = [k for k in range(len(p)) if k not in touching]
    assert free
    rho, cp = 2500.0, 900.0  # the default material
    capacity = rho * 4.0 / 3.0 * np.pi * p.radius[free] ** 3 * cp
    expected = 350.0 + sim.dt * 1e-3 / capacity
    assert np.allclose(p.temperature[free], expected, rtol=1e-14, atol=0.0)


def test_read_only_arrays_refuse_writes():
    sim = falling()
    for name in ("position", "radius", "id", "force"):
        view = getattr(sim.particles, name)
        assert not view.flags.writeable
        with pytest.raises(ValueError):
            view[0] = 0
    for name in ("velocity", "angular_velocity", "temperature", "heat_source"):
        assert getattr(sim.particles, name).flags.writeable


def test_views_alias_tdem_memory_and_outlive_the_simulation():
    sim = falling()
    position = sim.particles.position
    temperature = sim.particles.temperature
    assert np.shares_memory(position, sim.particles.position)
    sim.step(10)
    assert np.array_equal(position, sim.particles.position)  # the same memory, moved spheres
    copy = position.copy()
    del sim
    gc.collect()
    # The views hold the simulation: its arrays are still there (ASan would see a use after free).
    assert np.array_equal(position, copy)
    temperature[:] = 1.0
    assert temperature.sum() == len(temperature)


def test_renumbering_keeps_views_valid_and_by_id_follows_the_particles():
    # 2000 spheres run parallel, so the solver renumbers them along a Morton curve.
    sim = tdem.Simulation(tdem.Case.from_dict({"particles": {"count": 2000},
                                               "output": {"plots": False}}), threads=1)
    # Spheres thrown about at random cross the Morton cells, so the order changes.
    sim.particles.velocity[:] = np.random.default_rng(1).uniform(-0.5, 0.5, (2000, 3))
    view = sim.particles.position
    ids_before = sim.particles.id.copy()
    renumbered = sim.particles.renumberings
    for _ in range(100):  # every 8th list build renumbers
        sim.step(50)
        if sim.particles.renumberings > renumbered:
            break
    assert sim.particles.renumberings > renumbered
    assert np.shares_memory(view, sim.particles.position)
    assert not np.array_equal(ids_before, sim.particles.id)  # rows now hold other spheres
    order = np.argsort(sim.particles.id)
    assert np.array_equal(sim.particles.by_id("position"), sim.particles.position[order])


def test_a_checkpoint_continues_bit_for_bit(tmp_path):
    case = tdem.Case.from_toml(COUPLED_HEAT)
    sim = tdem.Simulation(case, threads=1)
    sim.step(50)
    sim.checkpoint(tmp_path / "sim.tdemckpt")
    sim.step(50)
    resumed = tdem.Simulation.from_checkpoint(case, tmp_path / "sim.tdemckpt", threads=1)
    assert resumed.step_count == 50
    resumed.step(50)
    assert resumed.time == sim.time
    assert_same_bits(state(resumed), state(sim))


def test_a_checkpoint_of_another_case_is_refused(tmp_path):
    sim = falling()
    sim.checkpoint(tmp_path / "sim.tdemckpt")
    other = tdem.Case.from_toml(FALLING_BED.replace("seed = 2", "seed = 3"))
    with pytest.raises(tdem.CaseError, match="another case"):
        tdem.Simulation.from_checkpoint(other, tmp_path / "sim.tdemckpt")


def test_settle_compress_and_heat_run_on_the_bed(tmp_path):
    case = tdem.Case.from_dict({"material": {"youngs_modulus": 1e8},
                                "container": {"radius": 0.01, "height": 0.1},
                                "particles": {"count": 150, "seed": 3},
                                "settle": {"max_time": 0.5, "min_time": 0.05,
                                           "kinetic_energy_per_particle": 1e-7},
                                "compress": {"plate_speed": 0.05},
                                "heat": {"duration": 1.0, "profile_times": [0.5, 1.0]}})
    sim = tdem.Simulation(case, threads=1)
    settled = sim.settle()
    assert settled["settled"] and settled["steps"] == sim.step_count
    compressed = sim.compress(target_pressures=[3e3, 1e4])
    assert [t["target_pressure"] for t in compressed["targets"]] == [3e3, 1e4]
    assert compressed["plate_curve"].shape[1] == 4
    assert sim.plate["z"] == compressed["targets"][-1]["plate_z"] or sim.plate["z"] < \
        compressed["targets"][-1]["plate_z"]
    heated = sim.heat(output=tmp_path / "heat")
    assert heated["kappa_eff"] > 0 and (tmp_path / "heat/profile.csv").exists()
    names = [w["name"] for w in sim.walls()]
    assert names == ["bottom", "side", "plate"]


def test_contacts_carry_hertz_forces_and_conductances():
    sim = tdem.Simulation(tdem.Case.from_dict({"material": {"youngs_modulus": 1e8},
                                               "container": {"radius": 0.01, "height": 0.1},
                                               "particles": {"count": 150, "seed": 3},
                                               "settle": {"max_time": 0.2, "min_time": 0.05}}),
                          threads=1)
    sim.settle()
    c = sim.contacts()
    assert len(c) > 100 and np.all(c["overlap"] > 0) and np.all(c["conductance"] > 0)
    r = sim.particles.radius
    r_eff = r[c["i"]] * r[c["j"]] / (r[c["i"]] + r[c["j"]])
    e_star = 1e8 / (2.0 * (1.0 - 0.2 ** 2))  # two spheres of E = 1e8 Pa, Poisson ratio 0.2
    hertz = 4.0 / 3.0 * e_star * np.sqrt(r_eff) * c["overlap"] ** 1.5
    assert np.allclose(c["normal_force"], hertz, rtol=1e-12, atol=0.0)
    t = sim.particles.temperature
    assert np.array_equal(c["heat_flow"], c["conductance"] * (t[c["j"]] - t[c["i"]]))
    assert np.allclose(np.linalg.norm(c["normal"], axis=1), 1.0, rtol=1e-14)
