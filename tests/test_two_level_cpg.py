"""The two-level CPG of the pneumatic quadruped (seed 000, Appendix A) without a body: rhythm and pattern.

Runs and measures: :mod:`bioloco_gym.claims.two_level_cpg`.
"""

import os
import pickle

import numpy as np
import pytest
from helpers import compiled_code_matches_numpy_bit_for_bit, numpy_avx512_levels, passes_without_numpy_avx512

from bioloco_gym.claims.two_level_cpg import extensor_phase_ms, gated_feedback_run, network_run, period_ms
from bioloco_gym.neural import two_level_kernel
from bioloco_gym.neural.two_level_cpg import (
    DRIVE,
    EXCITATORY,
    IDX,
    INHIBITORY,
    MOTOR_MAPS,
    N_TYPE1,
    NEURONS,
    TRANSITION_G_NAP,
    TRANSITION_TAU_H,
    TwoLevelNetwork,
    TwoLevelParams,
    TwoLevelState,
    population_output,
    two_level_initial_state,
    two_level_step,
)


@pytest.mark.parametrize("drive, expected_ms", [(1.4, 640.0), (2.0, 440.0)])
def test_rg_period_depends_on_tonic_drive_as_the_reference_states(drive, expected_ms):
    # controllers.md 1.3, sim-checked: d = 1.4 -> 0.64 s, d = 2.0 -> 0.44 s with tau_h,max(RG) = 300 ms.
    out = network_run(drive)
    assert period_ms(out[:, 0, IDX["RG_F"]]) == pytest.approx(expected_ms, rel=0.05)


def test_transition_neurons_burst_briefly_at_the_phase_switches():
    out = network_run(1.4)[:, 0]
    for name in ("PF_Td", "PF_Lo"):
        x = out[:, IDX[name]]
        assert 0.0 < np.mean(x > 0.5 * x.max()) < 0.15  # a burst, not a plateau over the phase


def test_low_drive_is_quiescent():
    out = network_run(1.0)  # reference: no oscillation, RG at about -42.5 mV
    assert np.ptp(out[-2000:, 0, IDX["RG_F"]]) < 1e-3


def test_rg_flexor_and_extensor_alternate():
    out = network_run(1.4)
    f, e = out[:, 0, IDX["RG_F"]], out[:, 0, IDX["RG_E"]]
    assert np.corrcoef(f, e)[0, 1] < -0.5


def test_step_is_pure_and_batched():
    params = TwoLevelParams()
    state = two_level_initial_state(3, extensor_first=np.array([False, True, False]))
    v_before = state.v.copy()
    new = two_level_step(state, params, feedback=np.zeros(3))
    np.testing.assert_array_equal(state.v, v_before)
    np.testing.assert_allclose(new.v[0], new.v[2])
    assert not np.allclose(new.v[0], new.v[1])


def test_the_pure_step_is_the_in_place_networks_step():
    # two_level_step builds a network for one step; a network kept from step to step must give the same numbers.
    # With numba, both step through the compiled step, and a state set from outside gets the compiled step's own
    # gates (on AVX-512 CPUs NumPy's exp would give other last bits).
    params = TwoLevelParams(drive=1.9, feedback_gain=0.03)
    coupling = np.array(
        [[0.0, -0.02, 0.02, 0.0], [-0.02, 0.0, 0.0, 0.02], [0.02, 0.0, 0.0, -0.02], [0.0, 0.02, -0.02, 0.0]]
    )
    state = two_level_initial_state(4, extensor_first=np.array([False, True, True, False]))
    network = TwoLevelNetwork(params, (4,), coupling)
    network.set_state(state)
    feedback = np.array([0.0, 1.0, 0.5, 0.0])
    for _ in range(300):
        state = two_level_step(state, params, feedback=feedback, coupling=coupling)
        network.step(feedback)
    np.testing.assert_array_equal(network.state.v, state.v)
    np.testing.assert_array_equal(network.state.h, state.h)
    assert_outputs_of_state(network)
    assert not np.array_equal(state.v, two_level_initial_state(4).v)


def assert_outputs_of_state(network: TwoLevelNetwork) -> None:
    """A network's outputs are eq. A4 of its state: bit for bit, unless its compiled step's exp (the C library's)
    rounds otherwise than NumPy's (AVX-512 CPUs)."""
    exact = network.backend == "numpy" or not two_level_kernel.AVAILABLE or compiled_code_matches_numpy_bit_for_bit()
    expected = population_output(network.state.v, network.params.neuron)
    np.testing.assert_allclose(network.outputs, expected, rtol=0, atol=0.0 if exact else 1e-15)


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_the_in_place_network_batches_over_envs_keeps_its_state_when_reconfigured_and_survives_a_pickle(backend):
    # The controller's TwoLevelNetwork: two robots' CPGs in one (envs, legs) batch step as two networks of one robot
    # each; configure() changes the parameters and nothing else; a pickled network goes on as the original.
    if backend == "numba" and not two_level_kernel.AVAILABLE:
        pytest.skip("numba is not installed (the 'fast' extra)")
    coupling = np.array([[0.0, -0.1, 0.1, 0.0], [-0.1, 0.0, 0.0, 0.1], [0.1, 0.0, 0.0, -0.1], [0.0, 0.1, -0.1, 0.0]])
    params = TwoLevelParams(drive=1.9, feedback_gain=0.05)
    starts = [two_level_initial_state(4, extensor_first=np.array(e)) for e in ([0, 1, 1, 0], [1, 1, 0, 0])]
    singles = [TwoLevelNetwork(params, (4,), coupling, backend=backend) for _ in starts]
    batch = TwoLevelNetwork(params, (2, 4), coupling, backend=backend)
    batch.set_state(TwoLevelState(v=np.stack([s.v for s in starts]), h=np.stack([s.h for s in starts])))
    feedback = np.array([[0.0, 1.0, 0.5, 0.0], [1.0, 0.0, 0.0, 0.2]])
    for network, start in zip(singles, starts, strict=True):
        network.set_state(start)
    for _ in range(400):
        batch.step(feedback)
        for i, network in enumerate(singles):
            network.step(feedback[i])
    for i, network in enumerate(singles):
        np.testing.assert_allclose(batch.state.v[i], network.state.v, rtol=0, atol=1e-9)
    before = singles[0].state
    singles[0].configure(TwoLevelParams(drive=1.4), None)
    np.testing.assert_array_equal(singles[0].state.v, before.v)
    copy = pickle.loads(pickle.dumps(singles[0]))
    for network in (singles[0], copy):
        for _ in range(50):
            network.step()
    np.testing.assert_array_equal(copy.state.v, singles[0].state.v)
    assert copy.backend == backend
    assert_outputs_of_state(copy)
    assert not np.array_equal(copy.state.v, before.v)


def _reference_step(v, h, params, feedback, coupling):
    """One exponential-Euler step of eqs. A1-A4 written neuron by neuron from the currents (controllers.md 1.1).

    With the gating frozen over the step, C dV/dt = -I(V) is linear in V: V relaxes towards V - I / g_total, where
    g_total = dI/dV, with time constant C / g_total. An independent check of the network's buffered arithmetic.
    """
    p = params.neuron
    excitatory = EXCITATORY + MOTOR_MAPS[params.motor_map]
    legs = v.shape[0]
    out = np.zeros_like(v)
    for leg in range(legs):
        for i, name in enumerate(NEURONS):
            v_half, k = (p.v_half_mn, p.k_mn) if name.startswith("Mn") else (p.v_half, p.k)
            x = v[leg, i]
            out[leg, i] = 1.0 / (1.0 + np.exp(-(x - v_half) / k)) if x >= p.v_th else 0.0  # eq. A4
    v_new, h_new = np.zeros_like(v), np.zeros_like(h)
    for leg in range(legs):
        for i, name in enumerate(NEURONS):
            x = v[leg, i]
            exc = sum(w * out[leg, IDX[pre]] for pre, post, w in excitatory if post == name)
            exc += DRIVE.get(name, 0.0) * params.drive
            inh = sum(w * out[leg, IDX[pre]] for pre, post, w in INHIBITORY if post == name)
            if name == "RG_F":
                inh += params.feedback_gain * feedback[leg]  # eq. A5's term, onto RG-F only
            if name in ("RG_F", "RG_E"):
                for other in range(legs):  # coupling[k, j]: from leg k onto leg j, RG-F to RG-F and RG-E to RG-E
                    w = coupling[other, leg]
                    exc, inh = (exc + w * out[other, i], inh) if w > 0 else (exc, inh - w * out[other, i])
            conductances = [(p.g_leak, p.e_leak if i < N_TYPE1 else p.e_leak_inter)]
            conductances += [(p.g_syn_e * exc, p.e_syn_e), (p.g_syn_i * inh, p.e_syn_i)]
            if i < N_TYPE1:  # type-1 populations: NaP and K currents too (A1); interneurons leak and synapses (A2)
                g_nap = {"RG": p.g_nap[0], "Mn": p.g_nap[2]}.get(name[:2], p.g_nap[1])
                g_nap = TRANSITION_G_NAP if name in ("PF_Td", "PF_Lo") else g_nap
                m_nap = 1.0 / (1.0 + np.exp(-(x + 47.1) / 3.1))
                m_k = 1.0 / (1.0 + np.exp(-(x + 44.5) / 5.0))
                conductances += [(g_nap * m_nap * h[leg, i], p.e_na), (p.g_k * m_k**4, p.e_k)]
            current = sum(g * (x - e) for g, e in conductances)
            g_total = sum(g for g, _ in conductances)
            v_inf = x - current / g_total
            v_new[leg, i] = v_inf + (x - v_inf) * np.exp(-params.dt_ms * g_total / p.c)
            if i < N_TYPE1:
                tau_max = {"RG": p.tau_h_rg}.get(name[:2], p.tau_h_other)
                tau_max = TRANSITION_TAU_H if name in ("PF_Td", "PF_Lo") else tau_max
                h_inf = 1.0 / (1.0 + np.exp((x + 51.0) / 4.0))
                tau_h = tau_max / np.cosh((x + 51.0) / 8.0)
                h_new[leg, i] = h_inf + (h[leg, i] - h_inf) * np.exp(-params.dt_ms / tau_h)
    return v_new, h_new


#: The backends this installation can step: NumPy's always, the compiled one with the "fast" extra (CI has it).
INSTALLED_BACKENDS = ["numpy"] + (["numba"] if two_level_kernel.AVAILABLE else [])
#: Not symmetric (the paper's coupling is), so that a transposed matrix would show.
ASYMMETRIC_COUPLING = np.array(
    [[0.0, -0.1, 0.05, 0.0], [-0.02, 0.0, 0.0, 0.1], [0.1, 0.0, 0.0, -0.05], [0.0, 0.02, -0.1, 0.0]]
)


@pytest.mark.parametrize("backend", INSTALLED_BACKENDS)
@pytest.mark.parametrize("motor_map", sorted(MOTOR_MAPS))
def test_the_network_step_is_eqs_a1_to_a4_neuron_by_neuron(motor_map, backend):
    # The network folds the equations into a few array operations on buffers (or one compiled loop); the reference
    # writes them out.
    coupling = ASYMMETRIC_COUPLING
    params = TwoLevelParams(drive=1.9, feedback_gain=0.3, motor_map=motor_map)
    rng = np.random.default_rng(5)
    network = TwoLevelNetwork(params, (4,), coupling, backend=backend)
    network.set_state(two_level_initial_state(4, extensor_first=np.array([False, True, True, False])))
    for _ in range(150):  # into the rhythm, so that every current and gate is away from its start
        network.step(rng.uniform(0.0, 1.0, 4))
    v, h = network.state.v, network.state.h
    assert np.ptp(v) > 30.0 and np.ptp(h[:, :N_TYPE1]) > 0.05
    for _ in range(20):
        feedback = rng.uniform(0.0, 1.0, 4)
        network.step(feedback)
        v, h = _reference_step(v, h, params, feedback, coupling)
        np.testing.assert_allclose(network.state.v, v, rtol=0, atol=1e-9)
        np.testing.assert_allclose(network.state.h, h, rtol=0, atol=1e-12)


def _stepped_pair(batch, motor_map, coupling, steps, seed=2):
    """NumPy's and the compiled network from one disturbed start, stepped ``steps`` times with random feedback (2 ms
    ticks of two 1 ms steps under one feedback, as the controller steps them)."""
    params = TwoLevelParams(drive=1.9, feedback_gain=0.3, motor_map=motor_map)
    rng = np.random.default_rng(seed)
    v = two_level_initial_state(batch[-1]).v + rng.uniform(-2.0, 2.0, batch + (len(NEURONS),))
    start = TwoLevelState(v=v, h=np.zeros_like(v))
    networks = [TwoLevelNetwork(params, batch, coupling, backend=backend) for backend in ("numpy", "numba")]
    for network in networks:
        network.set_state(start)
    for _ in range(steps // 2):
        feedback = rng.uniform(0.0, 1.0, batch) * (rng.random(batch) < 0.5)
        for network in networks:
            network.step(feedback, 2)
    assert np.ptp(networks[0].state.v) > 30.0 and not np.allclose(networks[0].state.v, v)  # in the rhythm
    return networks


@pytest.mark.skipif(not two_level_kernel.AVAILABLE, reason="numba is not installed (the 'fast' extra)")
@pytest.mark.parametrize(
    "batch, motor_map, coupled", [((4,), "fill_in", True), ((2, 4), "paper_touchdown", True), ((1,), "fill_in", False)]
)
def test_the_compiled_step_follows_the_numpy_step(batch, motor_map, coupled):
    # Over 3 s of rhythm from a disturbed start the two agree to rounding, whatever the platform's exp and BLAS.
    coupling = ASYMMETRIC_COUPLING if coupled else None
    numpy_network, compiled = _stepped_pair(batch, motor_map, coupling, 3000)
    np.testing.assert_allclose(compiled.state.v, numpy_network.state.v, rtol=0, atol=1e-8)
    np.testing.assert_allclose(compiled.state.h, numpy_network.state.h, rtol=0, atol=1e-10)
    np.testing.assert_allclose(compiled.outputs, numpy_network.outputs, rtol=0, atol=1e-10)


@pytest.mark.skipif(not two_level_kernel.AVAILABLE, reason="numba is not installed (the 'fast' extra)")
def test_the_compiled_step_gives_the_numpy_steps_numbers_bit_for_bit_for_the_controllers_four_legs(request):
    # The claim behind "the same trajectories bit for bit" (scripts/trajectory_fingerprint.py): the compiled step
    # repeats NumPy's operations, its matmul as BLAS's FMA chain. Only where NumPy's exp is the C library's.
    if not compiled_code_matches_numpy_bit_for_bit():
        if numpy_avx512_levels() and "NPY_DISABLE_CPU_FEATURES" not in os.environ:
            # NumPy's AVX-512 exp and cosh round otherwise than the C library's: hold the claim where NumPy runs
            # its other loops, as it does on a CPU without AVX-512.
            passes_without_numpy_avx512(request.node.nodeid)
            return
        pytest.skip("NumPy's exp/cosh differ from the C library's on this CPU: the backends agree to rounding only")
    numpy_network, compiled = _stepped_pair((4,), "fill_in", ASYMMETRIC_COUPLING, 3000)
    np.testing.assert_array_equal(compiled.state.v, numpy_network.state.v)
    np.testing.assert_array_equal(compiled.state.h, numpy_network.state.h)
    np.testing.assert_array_equal(compiled.outputs, numpy_network.outputs)


@pytest.mark.skipif(not two_level_kernel.AVAILABLE, reason="numba is not installed (the 'fast' extra)")
def test_compiled_code_loads_where_numba_has_nowhere_to_cache_it(monkeypatch):
    # A read-only install with no user cache folder: numba raises at cache=True (numba issue 5566).
    # bioloco_gym.compiled then compiles without the cache, for the CPG step and the muscle tick alike.
    import numba

    from bioloco_gym.compiled import compiled

    njit = numba.njit

    def njit_without_a_cache_location(*args, **kwargs):
        if kwargs.get("cache"):
            raise RuntimeError("cannot cache function: no locator available")
        return njit(*args, **kwargs)

    monkeypatch.setattr(numba, "njit", njit_without_a_cache_location)

    def twice(x):
        return 2.0 * x

    uncached = compiled(twice)
    assert type(uncached._cache).__name__ == "NullCache"  # compiled, not cached
    assert uncached(1.5) == 3.0
    # The CPG step compiled that way steps as the cached one.
    uncached_step = compiled(two_level_kernel.step_network.py_func)
    monkeypatch.undo()
    assert type(uncached_step._cache).__name__ == "NullCache"
    cached_run, uncached_run = (TwoLevelNetwork(TwoLevelParams(drive=1.9), (4,), backend="numba") for _ in range(2))
    for _ in range(50):
        cached_run.step(np.full(4, 0.5), 2)
    monkeypatch.setattr(two_level_kernel, "step_network", uncached_step)
    for _ in range(50):
        uncached_run.step(np.full(4, 0.5), 2)
    np.testing.assert_array_equal(uncached_run.state.v, cached_run.state.v)
    assert not np.array_equal(uncached_run.state.v, two_level_initial_state(4).v)


def test_a_network_steps_n_times_as_n_single_steps_and_names_its_backends(monkeypatch):
    params = TwoLevelParams(drive=1.9, feedback_gain=0.3)
    for backend in INSTALLED_BACKENDS:
        once, twice = (TwoLevelNetwork(params, (4,), ASYMMETRIC_COUPLING, backend=backend) for _ in range(2))
        for _ in range(100):
            once.step(np.full(4, 0.5), 2)
            twice.step(np.full(4, 0.5))
            twice.step(np.full(4, 0.5))
        np.testing.assert_array_equal(once.state.v, twice.state.v)
        copy = pickle.loads(pickle.dumps(once))
        assert copy.backend == backend
    with pytest.raises(ValueError, match="auto.*numpy.*numba"):
        TwoLevelNetwork(params, (4,), backend="cython")
    monkeypatch.setattr(two_level_kernel, "AVAILABLE", False)
    with pytest.raises(ValueError, match="fast"):
        TwoLevelNetwork(params, (4,), backend="numba")
    assert not TwoLevelNetwork(params, (4,))._compiled  # "auto" falls back to NumPy's step


def test_leg_load_feedback_lengthens_stance_and_cycle_and_too_much_stops_it():
    e0, f0 = gated_feedback_run(0.0)
    e1, f1 = gated_feedback_run(0.02)
    assert np.mean(e1 > f1) > np.mean(e0 > f0) + 0.01  # feedback inhibits RG-F: longer extensor phase
    assert period_ms(e1) > 1.05 * period_ms(e0)  # the cycle lengthens (paper: 0.47 -> 0.58 s on the robot)
    e2, f2 = gated_feedback_run(0.1)
    assert np.mean(e2 > f2) > 0.99  # too large a gain holds the leg in stance (paper: the robot fails)


def motoneurons_during_touch_down(motor_map):
    """Mean f(Mn1..Mn6) while PF_td bursts (above half its peak), neural model alone."""
    out = network_run(1.4, motor_map=motor_map)[:, 0]
    touch_down = out[:, IDX["PF_Td"]] > 0.5 * out[:, IDX["PF_Td"]].max()
    return {i: float(out[touch_down, IDX[f"Mn{i}"]].mean()) for i in range(1, 7)}


def test_the_papers_touch_down_synergy_fires_mn1_mn4_and_mn6_with_pf_td():
    # Section 3.2, Fig. 10: "when PF_td burst ..., Mn_1 for the scapula flexor, M_4 for the shoulder extensor, and M_6
    # for the two-joint muscle ... burst strongly"; the swing flexors stay silent.
    mn = motoneurons_during_touch_down("paper_touchdown")
    assert min(mn[1], mn[4], mn[6]) > 0.5 and max(mn[3], mn[5]) < 0.1, mn
    # Mechanism off: the fill-in map has no PF_td -> Mn1 synapse, and Mn1 is silent through touch-down.
    assert motoneurons_during_touch_down("fill_in")[1] < 0.1


def test_motor_maps_differ_only_in_the_touch_down_synergy():
    fill_in = {(pre, post): w for pre, post, w in MOTOR_MAPS["fill_in"]}
    paper = {(pre, post): w for pre, post, w in MOTOR_MAPS["paper_touchdown"]}
    assert set(fill_in) ^ set(paper) == {("PF_Lo", "Mn6"), ("PF_Td", "Mn1"), ("PF_Td", "Mn6")}
    assert all(fill_in[e] == paper[e] for e in set(fill_in) & set(paper))
    with pytest.raises(ValueError, match="paper_touchdown"):
        TwoLevelParams(motor_map="paper")


PF_ORDER = ("PF_Td", "PF_St", "PF_Lo", "PF_Sw")


def _pf_bursts():
    """Per PF neuron, over one RG cycle from RG-E's rise: (onset, centre) of its activity above half its peak."""
    out = network_run(1.4)[:, 0]
    rg_e = out[:, IDX["RG_E"]]
    cycle = np.flatnonzero((rg_e[:-1] < 0.2) & (rg_e[1:] >= 0.2))
    a, b = cycle[1], cycle[2]
    bursts = {}
    for name in PF_ORDER:
        x = out[a:b, IDX[name]]
        active = np.flatnonzero(x > 0.5 * x.max())
        # A burst that spans the cycle boundary (PF_Sw runs on into the next RG-E rise) is unwrapped first.
        if active[0] == 0 and active[-1] == b - a - 1:
            gap = np.argmax(np.diff(active)) + 1
            active = np.concatenate([active[gap:], active[:gap] + (b - a)])
        bursts[name] = (int(active[0]), float(active.mean()))
    return bursts, b - a


def test_pf_neurons_burst_in_order_td_st_lf_sw():
    # The paper (Fig. 10): the four PF neurons burst in the order td - st - lf - sw. Order of the burst centres.
    bursts, period = _pf_bursts()
    centres = [bursts[n][1] for n in PF_ORDER]
    assert centres == sorted(centres) and min(np.diff(centres)) > 0.05 * period, bursts


@pytest.mark.xfail(
    strict=True,
    reason="known gap: with the fill-in PF wiring PF_st (PF_sw) starts 7 ms before PF_td's (PF_lf's) 10 ms burst "
    "instead of after it: both are released by the same interneuron and PF_st has the stronger input "
    "(README, pneumatic quadruped)",
)
def test_pf_stance_and_swing_start_after_the_transition_bursts():
    bursts, _ = _pf_bursts()
    assert bursts["PF_St"][0] > bursts["PF_Td"][0] and bursts["PF_Sw"][0] > bursts["PF_Lo"][0], bursts


def test_load_feedback_lengthens_the_cycle_only_if_it_lasts_to_the_end_of_the_extensor_phase():
    # Eq. A5 inhibits RG-F, which ends the extensor phase by escaping from In-E's inhibition: only a load still on
    # when RG-F is about to escape delays the switch (the paper's prolonged stance). A load that is gone before
    # then (a foot that lifts before its CPG switches) leaves the cycle as it is, or shortens it. At the preset's
    # drive 1.9; the robot's cycle gap is measured against this (scripts/pneumatic_lever_scans.py gate_timing).
    own = gated_feedback_run(0.0, drive=1.9)
    extensor_ms = extensor_phase_ms(*own)
    early = gated_feedback_run(0.07, drive=1.9, window=(0.0, 0.8), extensor_ms=extensor_ms)[0]
    late = gated_feedback_run(0.07, drive=1.9, window=(0.8, np.inf), extensor_ms=extensor_ms)[0]
    assert period_ms(early) <= period_ms(own[0])
    assert period_ms(late) >= 1.2 * period_ms(own[0])
