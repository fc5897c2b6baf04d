"""The closed loop compiled end to end: the runner's and the batched runner's flight in one numba kernel.

:func:`fly_block` advances a batch of vehicles (one vehicle is a batch of one) over a
stretch of ticks with the multirate semantics of :func:`hexrotor_control.runner.run.simulate`
(module docstring there): odometry with the scenario's noise, the position loop (governor,
law, attitude calculation) every ``attitude_rate / position_rate`` ticks, the attitude loop
(command filter, law, mixer) every tick, the recorder's fields, the plant (with its rotor
faults) over the tick and the health check. Every piece is the kernel the node graph runs
too, called here instead of from Python: the plant models' kernels
(:mod:`hexrotor_sim.plant.dynamics`, :mod:`hexrotor_sim.plant.section_models`), the laws'
(:func:`~hexrotor_control.laws.ta_smrc._ta_smrc_step`, :func:`~hexrotor_control.laws.ga_stsmc._ga_stsmc_step`,
the baselines' in :mod:`hexrotor_control.laws.baselines`), the governor's, the attitude
calculation's, the command filter's and the mixer's. The parameters and the state arrays
are those of the :class:`~hexrotor_control.laws.loops.PositionLoop` and
:class:`~hexrotor_control.laws.loops.AttitudeLoop` objects the Python path builds (one
definition of each), updated in place.

What stays in Python, between stretches: the scenario expressions (the reference at the
position ticks, through the same scalar functions as the Python loop; the disturbances on the
plant's half-step grid, through the same vectorised ones), the odometry noise (each
vehicle's generator, drawn in the same order), and the mixer being told of a rotor fault
(:meth:`~hexrotor_control.laws.mixer.Mixer.set_efficiency`): a stretch ends at each tick
where that may happen. :func:`supported` is the rule for when this path is taken; the Python
loop (``compiled=False``) stays for anything else and is what ``test_compiled`` checks this
against, bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexrotor_control.laws import attitude_calculation, baselines, command_filter, ga_stsmc, governor, mixer, ta_smrc
from hexrotor_control.laws.attitude_calculation import _setpoint
from hexrotor_control.laws.baselines import pid_attitude_step, pid_position_step, smc_attitude_step, smc_position_step
from hexrotor_control.laws.command_filter import _filter_step
from hexrotor_control.laws.ga_stsmc import _ga_stsmc_step
from hexrotor_control.laws.governor import _governor_step
from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.laws.mixer import _allocate, _bounded_rows
from hexrotor_control.laws.ta_smrc import _ta_smrc_step
from hexrotor_control.laws.trajectory import ScenarioReference, attitude_setpoint
from hexrotor_sim._jit import cache_depends_on, njit
from hexrotor_sim.plant import dynamics, rotation, section_models
from hexrotor_sim.plant.disturbances import fill_many
from hexrotor_sim.plant.dynamics import rk4_advance
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler
from hexrotor_sim.plant.section_models import POINT_MASS, RIGID_BODY, ROTATIONAL, point_mass_advance, rotational_advance
from hexrotor_sim.plant.vehicle import known_efficiency, nominal_airframe
from hexrotor_sim.scenarios.schema import Scenario

#: position laws (None: an attitude-only scenario, no position loop) and attitude laws by kernel code
POSITION_CODES = {None: -1, "ta_smrc": 0, "smc": 1, "pid": 2}
ATTITUDE_CODES = {"ga_stsmc": 0, "smc": 1, "pid": 2}
MODEL_CODES = {RIGID_BODY: 0, POINT_MASS: 1, ROTATIONAL: 2}

#: most bytes of inputs a flight keeps for the next configuration (:meth:`_Flight.block_inputs`): a 10 s batch of 250 takes 0.4 GB
SHARED_BYTES = 1 << 29

#: why a row of the batch ended early (:data:`END_REASONS`); 0 while it flies
POSITION_LAW, ATTITUDE_LAW, ROTOR_COMMAND, NOT_FINITE, TOO_FAR, UPSIDE_DOWN = 1, 2, 3, 4, 5, 6


def supported(scenarios: Sequence[Scenario], config: LoopConfig) -> str | None:
    """None when the compiled loop flies these scenarios with this configuration; else why not (the Python loop flies them).

    It needs laws it has kernels for (:data:`POSITION_CODES`, :data:`ATTITUDE_CODES`), a plant
    model it knows (:data:`MODEL_CODES`) and no scenario the :class:`~hexrotor_control.runner.batch.BatchVehicle` refuses.
    """
    if config.position["controller"] not in POSITION_CODES:
        return f"position law {config.position['controller']!r} has no kernel in the compiled loop"
    if config.attitude["controller"] not in ATTITUDE_CODES:
        return f"attitude law {config.attitude['controller']!r} has no kernel in the compiled loop"
    for sc in scenarios:
        if sc.plant.model not in MODEL_CODES:
            return f"plant model {sc.plant.model!r} is not in the compiled loop"
    return None


@njit
def _position_law(code, dt, p, v, rp, rv, ra, pf, state, frozen, ta_gains):  # noqa: ANN001, ANN202
    """The position law ``code`` on a batch: force (B, 3), surface (B, 3) (NaN for PID)."""
    if code == 0:
        return _ta_smrc_step(dt, p, v, rp, rv, ra, pf[0:3], pf[3:6], pf[6:9], state, frozen, ta_gains)
    if code == 1:
        return smc_position_step(dt, p, v, rp, rv, ra, pf[0:3], pf[3:6], pf[6:9], pf[9], pf[10])
    u = pid_position_step(dt, p, v, rp, rv, ra, pf[0:3], pf[3:6], pf[6:9], pf[9], pf[10], state, frozen)
    return u, np.full(u.shape, np.nan)


@njit
def _attitude_law(code, dt, eta, w, ed, edd, eddd, af, inertia, k1, k2, integral, noise, frozen, ga_gains):  # noqa: ANN001, ANN202
    """The attitude law ``code`` on a batch: torque (B, 3), surface (B, 3) (NaN for PID)."""
    if code == 0:
        return _ga_stsmc_step(dt, eta, w, ed, edd, eddd, af[0:3], inertia, k1, k2, integral, noise, frozen, ga_gains)
    if code == 1:
        return smc_attitude_step(dt, eta, w, ed, edd, eddd, af[0:3], af[3:6], af[6:9], af[9], inertia)
    tau = pid_attitude_step(dt, eta, w, ed, edd, eddd, af[0:3], af[3:6], af[6:9], af[9], inertia, integral, frozen)
    return tau, np.full(tau.shape, np.nan)


@njit
def _plant(model, state, rotor, command, efficiency, alloc, phys, dist, h, n, aux):  # noqa: ANN001, ANN202
    """The plant model's kernel (:data:`MODEL_CODES`) over ``n`` steps (as each model's ``Plant.kernel`` calls it)."""
    if model == 0:
        rk4_advance(state, rotor, command, efficiency, alloc, phys, dist, h, n)
    elif model == 1:
        point_mass_advance(state, aux, phys, dist, h, n)
    else:
        rotational_advance(state, aux, rotor, command, efficiency, alloc, phys, dist, h, n)


@njit
def _put(rec, k, b, row, at):  # noqa: ANN001, ANN202
    """``rec[k, b, at : at + len(row)] = row``, element by element (a recorder field of tick ``k``, sample ``b``)."""
    for i in range(row.shape[0]):
        rec[k, b, at + i] = row[i]


@njit
def _end(b, k, code, alive, end_tick, end_code):  # noqa: ANN001, ANN202
    alive[b] = False
    end_tick[b] = k
    end_code[b] = code


@njit
def fly_block(  # noqa: ANN201, PLR0913, PLR0915
    k0, k1, every, sub, h, dt_pos, dt_att, single, divergence, model,
    state, rotor, command, efficiency, alloc, phys, aux, lo, hi, dist, dist_j0,
    fault_step, fault_row, fault_rotor, fault_eff, fault_next,
    noise_z, noise_std,
    refs, ref_base, cur_ref, setpoint, force,
    pos_code, pf, p_state, p_frozen, ta_gains,
    gov_on, gov_offset, gov_started, gov_clipped, gov_gains, calc,
    att_code, af, inertia, a_k1, a_k2, a_int, a_noise, a_frozen, ga_gains,
    filt_on, filt_x, filt_v, filt_started, filt_coef, filt_ff, filt_rff_on, filt_rff, filt_period, filt_last, filt_rd,
    mix_m, mix_eff, mix_pinv, w2_min, w2_max, w2_unit,
    rec_state, rec_ref, rec_force, rec_sp, rec_filt, rec_torque, rec_cmd, rec_sat, rec_asurf, rec_psurf, rec_dhat, rec_gains, rec_flags,
    alive, end_tick, end_code, fail_vec,
):  # fmt: skip
    """Fly ticks ``k0 .. k1 - 1`` of a batch (arrays with a leading batch axis B, updated in place); False once no row is alive.

    Per tick ``k`` (time ``k / attitude_rate``), as :func:`~hexrotor_control.runner.run.simulate`
    and :func:`~hexrotor_control.runner.batch.simulate_batch` do it:

    1. odometry: the true ``state`` plus ``noise_std`` (B, 4) times ``noise_z[:, k - k0]`` (12 per row);
    2. on a position tick, the reference ``refs[k // every - ref_base]`` (p, v, a, yaw, yaw rate;
       an attitude-only scenario: roll, pitch, yaw, thrust) into ``cur_ref``, then governor,
       position law ``pos_code``, attitude calculation ``calc`` = (mass, tan tilt, thrust min,
       max, enabled) into ``setpoint`` (B, 4) and ``force``, saturation back to the law and governor;
    3. command filter, attitude law ``att_code``, mixer, saturation back to the law;
    4. the recorder's fields of tick ``k`` into ``rec_*`` (tick-major, ``rec_flags``: which are recorded);
    5. the command clamped to ``[lo, hi]`` and held over ``sub`` plant steps of ``h`` (the plant model
       ``model``; rotor faults ``fault_*`` from their step on; disturbances ``dist`` on the half-step grid from
       ``dist_j0``), then the health check against ``cur_ref``'s position.

    A row whose law output is not finite ends at ``k`` (``end_code`` 1, 2), one that fails the
    health check at ``k + 1`` (4, 5, 6); ``single``: a non-finite rotor command ends it too
    (3, at ``k + 1``) instead of flying 0. ``fail_vec`` keeps the output that ended it.
    """
    nb = state.shape[0]
    meas = np.empty((nb, 13))
    rows3 = np.empty((11, nb, 3))  # scratch: (B, 3) each
    eta, ref_p, ref_v, ref_a = rows3[0], rows3[1], rows3[2], rows3[3]
    gp, gv, ga, angles = rows3[4], rows3[5], rows3[6], rows3[7]
    ed, edd, eddd = rows3[8], rows3[9], rows3[10]
    thrust = np.empty(nb)
    w2 = np.empty((nb, 6))
    cmd = np.empty((nb, 6))
    pos_surface = np.full((nb, 3), np.nan)
    zero3 = np.zeros(3)
    attitude_only = pos_code < 0
    rec_ref_on, rec_asurf_on, rec_psurf_on, rec_dhat_on, rec_gains_on = rec_flags[0], rec_flags[1], rec_flags[2], rec_flags[3], rec_flags[4]
    for k in range(k0, k1):
        # 1. odometry
        for b in range(nb):
            sp_, sv, sa, sw = noise_std[b, 0], noise_std[b, 1], noise_std[b, 2], noise_std[b, 3]
            for i in range(13):
                meas[b, i] = state[b, i]
            if not (sp_ == 0.0 and sv == 0.0 and sa == 0.0 and sw == 0.0):
                z = noise_z[b, k - k0]
                for i in range(3):
                    meas[b, i] = meas[b, i] + sp_ * z[i]
                    meas[b, 3 + i] = meas[b, 3 + i] + sv * z[3 + i]
                    meas[b, 10 + i] = meas[b, 10 + i] + sw * z[9 + i]
                r, p, y = quat_to_euler(meas[b, 6], meas[b, 7], meas[b, 8], meas[b, 9])
                meas[b, 6], meas[b, 7], meas[b, 8], meas[b, 9] = euler_to_quat(r + sa * z[6], p + sa * z[7], y + sa * z[8])
            eta[b, 0], eta[b, 1], eta[b, 2] = quat_to_euler(meas[b, 6], meas[b, 7], meas[b, 8], meas[b, 9])
        # 2. position loop
        if k % every == 0:
            row = refs[k // every - ref_base]
            for i in range(row.shape[0]):
                cur_ref[i] = row[i]
            if attitude_only:
                for b in range(nb):
                    for i in range(4):
                        setpoint[b, i] = cur_ref[i]
            else:
                for b in range(nb):
                    for i in range(3):
                        ref_p[b, i], ref_v[b, i], ref_a[b, i] = cur_ref[i], cur_ref[3 + i], cur_ref[6 + i]
                if gov_on:
                    _governor_step(dt_pos, meas[:, 0:3], meas[:, 3:6], ref_p, ref_v, ref_a, gov_offset, gov_started, gov_clipped, gov_gains, gp, gv, ga)
                    u, pos_surface = _position_law(pos_code, dt_pos, meas[:, 0:3], meas[:, 3:6], gp, gv, ga, pf, p_state, p_frozen, ta_gains)
                else:
                    u, pos_surface = _position_law(pos_code, dt_pos, meas[:, 0:3], meas[:, 3:6], ref_p, ref_v, ref_a, pf, p_state, p_frozen, ta_gains)
                yaw = cur_ref[9]
                for b in range(nb):
                    ux, uy, uz = u[b, 0], u[b, 1], u[b, 2]
                    for i in range(3):
                        force[b, i] = u[b, i]
                    sat = False
                    if math.isfinite(ux) and math.isfinite(uy) and math.isfinite(uz):
                        res = _setpoint(ux, uy, uz, yaw, calc[0], calc[1], calc[2], calc[3], calc[4] > 0.5)
                        setpoint[b, 0], setpoint[b, 1], setpoint[b, 2], setpoint[b, 3] = res[0], res[1], res[2], res[3]
                        sat = res[4]
                    else:
                        for i in range(4):
                            setpoint[b, i] = np.nan
                        if alive[b]:
                            fail_vec[b, 0], fail_vec[b, 1], fail_vec[b, 2] = ux, uy, uz
                            _end(b, k, 1, alive, end_tick, end_code)
                    if pos_code != 1:
                        p_frozen[b] = sat
                    gov_clipped[b] = sat
                if single and not alive[0]:
                    return False
            if filt_rff_on:  # a new setpoint: the fed-forward rate estimate (CommandFilter.new_input)
                for b in range(nb):
                    for i in range(3):
                        d = 0.0
                        if filt_started[0]:
                            d = setpoint[b, i] - filt_last[b, i]
                            if i == 2:
                                d = (d + math.pi) % (2.0 * math.pi) - math.pi
                        filt_last[b, i] = setpoint[b, i]
                        filt_rd[b, i] = filt_rff[i] * d / filt_period
        # 3. attitude loop
        for b in range(nb):
            angles[b, 0], angles[b, 1], angles[b, 2] = setpoint[b, 0], setpoint[b, 1], setpoint[b, 2]
            thrust[b] = setpoint[b, 3]
        if filt_on:
            if not filt_started[0]:
                filt_x[:] = angles
                filt_v[:] = 0.0
                filt_started[0] = True
            _filter_step(angles, filt_rd, filt_x, filt_v, filt_coef, ed, edd, eddd)
            if filt_ff != 1.0:
                for b in range(nb):
                    for i in range(3):
                        eddd[b, i] *= filt_ff
        else:
            ed[:] = angles
            edd[:] = 0.0
            eddd[:] = 0.0
        tau, att_surface = _attitude_law(att_code, dt_att, eta, meas[:, 10:13], ed, edd, eddd, af, inertia, a_k1, a_k2, a_int, a_noise, a_frozen, ga_gains)
        for b in range(nb):
            if alive[b] and not (math.isfinite(tau[b, 0]) and math.isfinite(tau[b, 1]) and math.isfinite(tau[b, 2])):
                fail_vec[b, 0], fail_vec[b, 1], fail_vec[b, 2] = tau[b, 0], tau[b, 1], tau[b, 2]
                _end(b, k, 2, alive, end_tick, end_code)
        if single and not alive[0]:
            return False
        flagged = _allocate(mix_pinv, thrust, tau, w2_min, w2_max, w2)
        saturated = _bounded_rows(mix_m, mix_eff, mix_pinv, thrust, tau, flagged, w2_min, w2_max, w2_unit, w2)
        for b in range(nb):
            for i in range(6):
                cmd[b, i] = math.sqrt(w2[b, i])
            if att_code != 1:
                a_frozen[b] = saturated[b]
        # 4. the recorder's fields
        for b in range(nb):
            _put(rec_state, k, b, state[b], 0)
            _put(rec_sp, k, b, setpoint[b], 0)
            _put(rec_filt, k, b, ed[b], 0)
            _put(rec_torque, k, b, tau[b], 0)
            _put(rec_cmd, k, b, cmd[b], 0)
            rec_sat[k, b] = 1.0 if saturated[b] else 0.0
            if attitude_only:
                _put(rec_force, k, b, zero3, 0)
            else:
                _put(rec_force, k, b, force[b], 0)
                if rec_ref_on:
                    _put(rec_ref, k, b, cur_ref[0:6], 0)
            if rec_asurf_on:
                _put(rec_asurf, k, b, att_surface[b], 0)
            if rec_psurf_on:
                _put(rec_psurf, k, b, pos_surface[b], 0)
            if rec_dhat_on:
                _put(rec_dhat, k, b, p_state[b], 0)
            if rec_gains_on:
                _put(rec_gains, k, b, a_k1[b], 0)
                _put(rec_gains, k, b, a_k2[b], 3)
        # 5. the plant over the tick, then the health check
        for b in range(nb):
            if model == 1:  # the ideal-attitude point mass holds the setpoint
                state[b, 6], state[b, 7], state[b, 8], state[b, 9] = euler_to_quat(setpoint[b, 0], setpoint[b, 1], setpoint[b, 2])
                aux[b, 0] = setpoint[b, 3]
            finite = True
            for i in range(6):
                c = cmd[b, i]
                if not math.isfinite(c):
                    finite = False
                    c = 0.0
                command[b, i] = min(max(c, lo[b, 0]), hi[b, 0])
            if single and not finite:  # recorded, as the Python loop has when the plant refuses the command
                for i in range(6):
                    fail_vec[b, i] = cmd[b, i]
                _end(b, k + 1, 3, alive, end_tick, end_code)
                return False
        first, last = k * sub, (k + 1) * sub
        a = first
        while a < last:
            stop = last
            while fault_next[0] < fault_step.shape[0] and fault_step[fault_next[0]] <= a:
                j = fault_next[0]
                efficiency[fault_row[j], fault_rotor[j]] = fault_eff[j]
                fault_next[0] += 1
            if fault_next[0] < fault_step.shape[0] and fault_step[fault_next[0]] < last:
                stop = fault_step[fault_next[0]]
            c0 = 2 * a - dist_j0
            _plant(model, state, rotor, command, efficiency, alloc, phys, dist[:, :, c0 : c0 + 2 * (stop - a) + 1], h, stop - a, aux)
            a = stop
        while fault_next[0] < fault_step.shape[0] and fault_step[fault_next[0]] <= last:
            j = fault_next[0]
            efficiency[fault_row[j], fault_rotor[j]] = fault_eff[j]
            fault_next[0] += 1
        any_alive = False
        rx, ry, rz = cur_ref[0], cur_ref[1], cur_ref[2]
        for b in range(nb):
            if not alive[b]:
                continue
            finite = True
            for i in range(13):
                if not math.isfinite(state[b, i]):
                    finite = False
            if not finite:
                _end(b, k + 1, 4, alive, end_tick, end_code)
            elif not attitude_only and math.sqrt((state[b, 0] - rx) ** 2 + (state[b, 1] - ry) ** 2 + (state[b, 2] - rz) ** 2) > divergence:
                _end(b, k + 1, 5, alive, end_tick, end_code)
            elif 1.0 - 2.0 * (state[b, 6] ** 2 + state[b, 7] ** 2) < 0.0:
                _end(b, k + 1, 6, alive, end_tick, end_code)
            else:
                any_alive = True
        if not any_alive:
            return False
    return True


#: every module whose kernels are compiled into the loop: an edit in one recompiles it
cache_depends_on(
    (_position_law, _attitude_law, _plant, _put, _end, fly_block),
    (attitude_calculation, baselines, command_filter, ga_stsmc, governor, mixer, ta_smrc, dynamics, rotation, section_models),
)


def _v3(x: object) -> np.ndarray:
    return np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), (3,)))


def _law_arrays(pos_loop: PositionLoop | None, att_loop: AttitudeLoop, n: int) -> dict:
    """The loops' parameters and state in the kernel's layout: views of the loop objects' arrays where they have state."""
    zeros3, never = np.zeros((n, 3)), np.zeros(n, dtype=bool)
    ta_gains = (0.5, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0)
    pf, p_state, p_frozen = np.zeros(11), zeros3, never
    if pos_loop is not None:
        law = pos_loop.law
        if law.name == "ta_smrc":
            pf[0:9] = np.concatenate([law.c1, law.c2, law.a])
            p_state, p_frozen, ta_gains = law.disturbance_estimate.reshape(n, 3), law._frozen, law._gains
        elif law.name == "smc":
            pf[:] = [*_v3(law.lam), *_v3(law.ks), *_v3(law.K), law.phi, law.g]
        else:
            pf[:] = [*_v3(law.kp), *_v3(law.ki), *_v3(law.kd), law.integral_max, law.g]
            p_state, p_frozen = law.integral.reshape(n, 3), law._frozen
    law = att_loop.law
    af = np.zeros(10)
    a_k1 = a_k2 = a_int = zeros3
    a_noise, a_frozen = np.zeros((n, 6)), never
    ga_gains = (0.0,) * 16
    if law.name == "ga_stsmc":
        af[0:3] = law.c3
        a_k1, a_k2, a_int = law.k1.reshape(n, 3), law.k2.reshape(n, 3), law.integral.reshape(n, 3)
        a_noise, a_frozen, ga_gains = law.noise, law._frozen, law._gains
    elif law.name == "smc":
        af[:] = [*_v3(law.c), *_v3(law.ks), *_v3(law.K), law.phi]
    else:
        af[:] = [*_v3(law.kp), *_v3(law.ki), *_v3(law.kd), law.integral_max]
        a_int, a_frozen = law.integral.reshape(n, 3), law._frozen
    return {
        "pf": pf, "p_state": p_state, "p_frozen": p_frozen, "ta_gains": tuple(float(x) for x in ta_gains),
        "af": af, "inertia": _v3(law.inertia), "a_k1": a_k1, "a_k2": a_k2, "a_int": a_int, "a_noise": a_noise, "a_frozen": a_frozen,
        "ga_gains": tuple(float(x) for x in ga_gains),
    }  # fmt: skip


def _efficiency_ticks(scenarios: Sequence[Scenario], period: float) -> list[int]:
    """The ticks at which a mixer may be told of a rotor fault: 0 (the loop asks from the first tick) and each detection's first tick."""
    ticks = set()
    for sc in scenarios:
        if not (sc.allocation.reallocate and sc.faults):
            continue
        ticks.add(0)
        for f in sc.faults:
            at = f.time + sc.allocation.detection_delay
            k = max(0, math.ceil((at - 1e-12) / period) - 1)
            while not at <= k * period + 1e-12:  # known_efficiency's test, at the tick's time
                k += 1
            ticks.add(k)
    return sorted(ticks)


def fly(
    scenarios: Sequence[Scenario],
    config: LoopConfig,
    dt: float = 1e-3,
    divergence_error: float = 50.0,
    single: bool = False,
    duration: float | None = None,
    block_bytes: int = 1 << 24,
    shared: dict | None = None,
) -> tuple[object, list[int], list[str]]:
    """Fly scenarios of one reference and duration with :func:`fly_block`: the recorder, the ticks each sample flew and its status.

    ``single``: the single runner's semantics and messages (one scenario, recorder without a
    batch axis); otherwise the batched runner's. ``block_bytes`` bounds the disturbance
    samples held at once (a stretch of ticks is at most that many bytes of them). ``shared``: a
    dict that keeps each stretch's inputs (disturbances, noise, references) for the next
    flight of the same scenarios with another configuration (:meth:`_Flight.block_inputs`).
    """
    f = _Flight(list(scenarios), config, dt, divergence_error, single, duration)
    span = max(1, min(4096, block_bytes // (f.n * 9 * 8 * 2 * f.veh.sub)))
    noise = np.zeros((f.n, span, 12))
    k0 = 0
    with np.errstate(all="ignore"):  # a dead sample's NaNs are its own
        while k0 < f.ticks:
            f.tell_mixer(k0)
            k1 = min(f.ticks, k0 + span, *(f.eff_ticks[:1] or [f.ticks]))
            going = fly_block(k0, k1, *f.head, *f.block_inputs(k0, k1, noise, shared), *f.position, *f.attitude, *f.mixing(), *f.recording)
            k0 = k1
            if not going:
                break
    rows = [int(x) for x in f.end_tick]
    rec = f.rec
    rec.t[:] = np.arange(f.ticks) * f.veh.period
    rec.n = rec._k0 = max(rows)
    return rec, rows, [_status(int(f.end_code[b]), rows[b], f.fail_vec[b], f.veh.period, divergence_error, single) for b in range(f.n)]


class _Flight:
    """What :func:`fly` hands :func:`fly_block`: the vehicles, the loops' arrays, the recorder's, and each stretch's inputs."""

    def __init__(self, scenarios: list[Scenario], config: LoopConfig, dt: float, divergence_error: float, single: bool, duration: float | None) -> None:
        from hexrotor_control.runner.batch import BatchVehicle
        from hexrotor_control.runner.run import Recorder

        self.scenarios = scenarios
        self.n = n = len(scenarios)
        self.sc0 = sc0 = scenarios[0]
        self.af = af = nominal_airframe()
        self.veh = veh = BatchVehicle(scenarios, config.attitude_rate, dt, divergence_error)
        self.ticks = veh.ticks if duration is None else int(round(duration / veh.period))
        self.single = single
        batch = None if single else n
        pos_loop = None if sc0.is_attitude_only else PositionLoop(config, af, batch=batch)
        att_loop = AttitudeLoop(config, af, batch=batch)
        self.ref_fn = None if sc0.is_attitude_only else ScenarioReference(sc0.compile())
        self.every = every = check_rates(config.position_rate, config.attitude_rate)
        self.rec = Recorder(self.ticks, batch, att_loop.law, None if pos_loop is None else pos_loop.law)
        self.mixer = att_loop.mixer
        self.eff_ticks = _efficiency_ticks(scenarios, veh.period)
        self._known: list[list[float] | None] = [None] * n
        self._dists = [(b, d) for b, d in enumerate(veh._dist) if d is not None]
        self._key = (tuple(map(id, scenarios)), dt, veh.sub, every, self.ticks)  # what the inputs of a stretch depend on
        # the outputs: which rows fly on, where each ended and why
        self.alive = np.ones(n, dtype=bool)
        self.end_tick = np.full(n, self.ticks, dtype=np.int64)
        self.end_code = np.zeros(n, dtype=np.int64)
        self.fail_vec = np.zeros((n, 6))
        aux = veh.aux if veh.aux is not None else np.zeros((n, 1))
        self.head = (every, veh.sub, veh.dt, pos_loop.dt if pos_loop else 0.0, att_loop.dt, single, float(divergence_error), MODEL_CODES[sc0.plant.model])
        self.head += (veh.state, veh.rotor, veh.command, veh.efficiency, veh.alloc, veh.phys, aux, veh.lo, veh.hi)
        f = veh._faults
        self.faulting = (
            *(np.array([x[i] for x in f], dtype=np.int64) for i in range(3)),
            np.array([x[3] for x in f], dtype=float),
            np.zeros(1, dtype=np.int64),
        )
        setpoint = np.zeros((n, 4))
        setpoint[:, 3] = af.mass * af.gravity  # the attitude loop's setpoint before the first position tick: hover
        self.held = (np.zeros(11), setpoint, np.zeros((n, 3)))  # the reference, setpoint and force held between position ticks
        law = _law_arrays(pos_loop, att_loop, n)
        self.position = (POSITION_CODES[None if pos_loop is None else pos_loop.law.name], law["pf"], law["p_state"], law["p_frozen"], law["ta_gains"])
        no_b = np.zeros(n, dtype=bool)
        if pos_loop is None:
            self.position += (False, np.zeros((n, 6)), no_b, no_b.copy(), (0.0,) * 6, np.zeros(5))
        else:
            gov, calc = pos_loop.governor, pos_loop.calc
            limits = np.array([calc.mass, calc.tan_tilt, calc.thrust_min, calc.thrust_max, float(calc.enabled)])
            self.position += (bool(gov.enabled), gov.offset, gov._started, gov._clipped, gov._gains, limits)
        filt = att_loop.filter
        self.attitude = (ATTITUDE_CODES[att_loop.law.name], *(law[k] for k in ("af", "inertia", "a_k1", "a_k2", "a_int", "a_noise", "a_frozen", "ga_gains")))
        filter_state = (np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(1, dtype=bool))  # x, v, started (the first input is taken as is)
        self.attitude += (bool(filt.enabled), *filter_state, filt._coef if filt.enabled else np.zeros(10), float(filt.acceleration_feedforward))
        rff = np.ascontiguousarray(filt.rate_feedforward, dtype=float)
        self.attitude += (bool(rff.any()), rff, float(filt.input_period), np.zeros((n, 3)), np.zeros((n, 3)))  # the rate feed-forward: last setpoint, rate
        self.attitude += (np.ascontiguousarray(self.mixer.m, dtype=float),)
        big, live = self.rec.big, set(self.rec.live)
        fields = ("state", "ref", "force", "setpoint", "filtered", "torque", "rotor_cmd", "saturated", "att_surface", "pos_surface", "d_hat")
        flags = np.array([k in live for k in ("ref", "att_surface", "pos_surface", "d_hat", "gains")])
        self.recording = (*(big[k] for k in fields), big.get("gains", np.zeros((1, 1, 6))), flags, self.alive, self.end_tick, self.end_code, self.fail_vec)

    def tell_mixer(self, k: int) -> None:
        """At a tick where a mixer may learn of a fault, tell it (as the Python loop does, sample by sample)."""
        if not (self.eff_ticks and self.eff_ticks[0] <= k):
            return
        self.eff_ticks.pop(0)
        t = k * self.veh.period
        for b, sc in enumerate(self.scenarios):
            eff = known_efficiency(sc, t)
            if eff is not None and eff != self._known[b]:
                self.mixer.set_efficiency(eff, row=None if self.single else b)
                self._known[b] = eff

    def mixing(self) -> tuple:
        """The mixer's efficiencies and pseudo-inverse now (told of a fault, it has new ones) and its bounds."""
        m = self.mixer
        return np.ascontiguousarray(m.efficiency, dtype=float).reshape(-1, 6), m._pinv, m.w2_min, m.w2_max, m.w2_unit

    def block_inputs(self, k0: int, k1: int, noise: np.ndarray, shared: dict | None = None) -> tuple:
        """Ticks ``k0 .. k1 - 1``'s disturbances (half-step grid), odometry noise and references at their position ticks.

        ``shared``: these inputs of the same scenarios flown before with the same rates and
        plant step (another configuration: a campaign's next pair), kept there by stretch.
        """
        veh, every, n = self.veh, self.every, self.n
        j0 = 2 * k0 * veh.sub
        first = -(-k0 // every)  # the stretch's first position tick, counted in position ticks
        key = (self._key, k0, k1)
        if shared is not None and key in shared:
            dist, noise, refs = shared[key]
        else:
            dist = np.zeros((n, 9, 2 * (k1 - k0) * veh.sub + 1))  # a sample without disturbances keeps its zeros
            if self._dists:
                fill_many([d for _, d in self._dists], j0, dist, [b for b, _ in self._dists])
            for b in veh._noisy:  # each sample's generator, in its order
                veh.vehicles[b]._rng.standard_normal(out=noise[b, : k1 - k0])
            times = [p * every * veh.period for p in range(first, (k1 - 1) // every + 1)]  # as the Python loop's tick * period
            if self.ref_fn is not None:
                refs = self.ref_fn.rows(times)
            else:
                refs = np.array([_setpoint_row(attitude_setpoint(self.sc0, t, self.af.mass, self.af.gravity)) for t in times]).reshape(-1, 11)
            size = dist.nbytes + noise[:, : k1 - k0].nbytes + refs.nbytes
            if shared is not None and shared.get("bytes", 0) + size <= SHARED_BYTES:
                shared[key] = (dist, noise[:, : k1 - k0].copy(), refs)
                shared["bytes"] = shared.get("bytes", 0) + size
        return (dist, j0, *self.faulting, noise, np.ascontiguousarray(veh._std, dtype=float), refs, first, *self.held)


def _status(code: int, rows: int, vec: np.ndarray, period: float, divergence_error: float, single: bool) -> str:
    """A sample's status from its end, in the words of the Python loop (single or batched)."""
    if code == 0:
        return "ok"
    k = rows if code in (POSITION_LAW, ATTITUDE_LAW) else rows - 1  # the tick it ended in
    if code in (POSITION_LAW, ATTITUDE_LAW) and not single:
        why = "control law produced non-finite output"
    else:
        why = {
            POSITION_LAW: f"position law produced non-finite output {vec[:3]}",
            ATTITUDE_LAW: f"attitude law produced non-finite torque {vec[:3]}",
            ROTOR_COMMAND: f"non-finite rotor speed command {vec}",
            NOT_FINITE: "non-finite state",
            TOO_FAR: f"position error above {divergence_error} m",
            UPSIDE_DOWN: "vehicle upside down",
        }[code]
    return f"diverged at t={k * period:.3f} s: {why}"


def _setpoint_row(sp: object) -> list[float]:
    return [sp.roll, sp.pitch, sp.yaw, sp.thrust, *([0.0] * 7)]
