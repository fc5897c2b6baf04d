"""The closed loop's kernel: :func:`fly_block` flies a stretch of ticks for a batch of vehicles.

One numba kernel for odometry noise, the position loop's period
(:func:`~hexrotor_control.laws.position_kernel.position_tick`: governor, law, attitude
calculation), the attitude loop's (:func:`~hexrotor_control.laws.attitude_kernel.attitude_tick`:
command filter, law, mixer), the recorder's fields, the plant (with its rotor faults) and the
health check: the tick functions the nodes call, with the loops' packed constants. The Python
driver that prepares its arrays and runs it stretch by stretch is
:mod:`hexrotor_control.runner.compiled`.
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_control.laws import (
    attitude_calculation,
    attitude_kernel,
    baselines,
    command_filter,
    ga_stsmc,
    mixer,
    position_kernel,
    registry,
    ta_smrc,
    trajectory,
)
from hexrotor_control.laws.attitude_kernel import attitude_tick
from hexrotor_control.laws.command_filter import feedforward_rate
from hexrotor_control.laws.position_kernel import position_tick
from hexrotor_sim._jit import cache_depends_on, njit
from hexrotor_sim.plant import dynamics, odometry, rotation, section_models
from hexrotor_sim.plant import health as health_codes
from hexrotor_sim.plant.dynamics import rk4_advance
from hexrotor_sim.plant.health import SANE, health
from hexrotor_sim.plant.odometry import add_noise
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler
from hexrotor_sim.plant.section_models import POINT_MASS, RIGID_BODY, ROTATIONAL, point_mass_advance, rotational_advance

MODEL_CODES = {RIGID_BODY: 0, POINT_MASS: 1, ROTATIONAL: 2}

#: why a row of the batch ended early (``compiled._status`` names them); 0 while it flies. A health check's code ``c`` ends it with ``ROTOR_COMMAND + c``
POSITION_LAW, ATTITUDE_LAW, ROTOR_COMMAND = 1, 2, 3
NOT_FINITE, TOO_FAR, UPSIDE_DOWN = ROTOR_COMMAND + health_codes.NOT_FINITE, ROTOR_COMMAND + health_codes.TOO_FAR, ROTOR_COMMAND + health_codes.UPSIDE_DOWN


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
def _put(rec, k, b, src, at):  # noqa: ANN001, ANN202
    """``rec[k, b, at : at + n] = src[b]`` (``src`` (B, n)), element by element (a recorder field of tick ``k``, sample ``b``).

    Indexed, not sliced: in the compiled loop a view per vehicle and field is a reference count
    taken and dropped (atomic operations), which cost more than the copy.
    """
    for i in range(src.shape[1]):
        rec[k, b, at + i] = src[b, i]


@njit
def _put_head(rec, k, b, vec, n):  # noqa: ANN001, ANN202
    """``rec[k, b, :n] = vec[:n]`` (:func:`_put` of one vector for every sample)."""
    for i in range(n):
        rec[k, b, i] = vec[i]


@njit
def _end(b, k, code, alive, end_tick, end_code):  # noqa: ANN001, ANN202
    alive[b] = False
    end_tick[b] = k
    end_code[b] = code


@njit
def fly_block(  # noqa: ANN201, PLR0913, PLR0915
    k0, k1, every, sub, h, single, attitude_only, divergence, model,
    state, rotor, command, efficiency, alloc, phys, aux, lo, hi, dist, dist_j0,
    fault_step, fault_row, fault_rotor, fault_eff, fault_next,
    noise_z, noise_std,
    refs, ref_base, cur_ref, setpoint, force,
    pos_c, gov_offset, gov_started, gov_clipped, p_state, p_frozen,
    att_c, a_k1, a_k2, a_int, a_noise, a_frozen,
    filt_on, filt_x, filt_v, filt_started, filt_rff, filt_period, filt_last, filt_rd,
    mix_eff, mix_pinv,
    rec_state, rec_ref, rec_force, rec_sp, rec_filt, rec_torque, rec_cmd, rec_sat, rec_asurf, rec_psurf, rec_dhat, rec_gains, rec_flags,
    alive, end_tick, end_code, fail_vec,
    late_buf, late_ticks,
):  # fmt: skip
    """Fly ticks ``k0 .. k1 - 1`` of a batch (arrays with a leading batch axis B, updated in place); False once no row is alive.

    Per tick ``k`` (time ``k / attitude_rate``), as :func:`~hexrotor_control.runner.run.simulate`
    and :func:`~hexrotor_control.runner.batch.simulate_batch` do it:

    1. odometry: the true ``state`` plus ``noise_std`` (B, 4) times ``noise_z[:, k - k0]`` (12 per row),
       ``late_ticks[b]`` ticks late when ``late_buf`` (B, S, 13) keeps more than one tick (a ring of the last S samples);
    2. on a position tick, the reference ``refs[k // every - ref_base]`` (p, v, a, yaw, yaw rate;
       an attitude-only scenario: roll, pitch, yaw, thrust) into ``cur_ref``, then the position
       loop's period (:func:`~hexrotor_control.laws.position_kernel.position_tick` with its
       constants ``pos_c``: governor, law, attitude calculation, saturation back to both) into
       ``setpoint`` (B, 4) and ``force``, and the setpoint's fed-forward rate;
    3. the attitude loop's period (:func:`~hexrotor_control.laws.attitude_kernel.attitude_tick`
       with its constants ``att_c``: command filter, law, mixer, saturation back to the law);
    4. the recorder's fields of tick ``k`` into ``rec_*`` (tick-major, ``rec_flags``: which are recorded);
    5. the command clamped to ``[lo, hi]`` and held over ``sub`` plant steps of ``h`` (the plant model
       ``model``; rotor faults ``fault_*`` from their step on; disturbances ``dist`` on the half-step grid from
       ``dist_j0``), then the health check against ``cur_ref``'s position.

    A row whose law output is not finite ends at ``k`` (``end_code`` 1, 2), one that fails the
    health check at ``k + 1`` (4, 5, 6); ``single`` (the loops' constants stop at a law output
    that is not finite): a non-finite rotor command ends it too (3, at ``k + 1``) instead of
    flying 0. ``fail_vec`` keeps the output that ended it.
    """
    nb = state.shape[0]
    meas = np.empty((nb, 13))
    rows3 = np.empty((4, nb, 3))  # scratch: (B, 3) each
    eta, ref_p, ref_v, ref_a = rows3[0], rows3[1], rows3[2], rows3[3]
    angles = np.empty((nb, 3))
    thrust = np.empty(nb)
    codes = np.zeros(nb, dtype=np.int64)
    pos_out = np.full(23 * nb, np.nan)  # position_tick's outputs; the surface NaN until the block's first position tick
    pos_rows, pos_sp = pos_out[0 : 15 * nb].reshape((5, nb, 3)), pos_out[15 * nb :].reshape((nb, 8))
    u, pos_surface = pos_rows[3], pos_rows[4]
    att_out = np.empty(22 * nb)  # attitude_tick's outputs
    att_rows, cmd, saturated = att_out[0 : 15 * nb].reshape((5, nb, 3)), att_out[15 * nb : 21 * nb].reshape((nb, 6)), att_out[21 * nb :]
    ed, tau, att_surface = att_rows[0], att_rows[3], att_rows[4]
    zero3 = np.zeros(3)
    feeds_rate = filt_rff[0] != 0.0 or filt_rff[1] != 0.0 or filt_rff[2] != 0.0
    rec_ref_on, rec_asurf_on, rec_psurf_on, rec_dhat_on, rec_gains_on = rec_flags[0], rec_flags[1], rec_flags[2], rec_flags[3], rec_flags[4]
    for k in range(k0, k1):
        # 1. odometry
        for b in range(nb):
            for i in range(13):
                meas[b, i] = state[b, i]
        add_noise(meas, noise_std, noise_z, k - k0)
        depth = late_buf.shape[1]
        if depth > 1:  # a late odometry: the sample of tick k - late_ticks[b] (before the first: the first)
            for b in range(nb):
                for j in range(depth if k == 0 else 1):
                    for i in range(13):
                        late_buf[b, (k + j) % depth, i] = meas[b, i]
                src = max(k - late_ticks[b], 0) % depth
                for i in range(13):
                    meas[b, i] = late_buf[b, src, i]
        for b in range(nb):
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
                p, v = meas[:, 0:3], meas[:, 3:6]
                position_tick(pos_c, p, v, ref_p, ref_v, ref_a, cur_ref[9], gov_offset, gov_started, gov_clipped, p_state, p_frozen, pos_out)
                for b in range(nb):
                    for i in range(3):
                        force[b, i] = u[b, i]
                    for i in range(4):
                        setpoint[b, i] = pos_sp[b, i]
                    if alive[b] and not (math.isfinite(u[b, 0]) and math.isfinite(u[b, 1]) and math.isfinite(u[b, 2])):
                        fail_vec[b, 0], fail_vec[b, 1], fail_vec[b, 2] = u[b, 0], u[b, 1], u[b, 2]
                        _end(b, k, POSITION_LAW, alive, end_tick, end_code)
                if single and not alive[0]:
                    return False
            if feeds_rate:  # a new setpoint: its fed-forward rate
                feedforward_rate(setpoint, filt_last, filt_started[0], filt_rff, filt_period, filt_rd)
        # 3. attitude loop
        for b in range(nb):
            angles[b, 0], angles[b, 1], angles[b, 2] = setpoint[b, 0], setpoint[b, 1], setpoint[b, 2]
            thrust[b] = setpoint[b, 3]
        if filt_on and not filt_started[0]:  # the filter starts at rest at its first input
            filt_x[:] = angles
            filt_v[:] = 0.0
            filt_started[0] = True
        attitude_tick(att_c, angles, filt_rd, thrust, eta, meas[:, 10:13], filt_x, filt_v, a_k1, a_k2, a_int, a_noise, a_frozen, mix_eff, mix_pinv, att_out)
        for b in range(nb):
            if alive[b] and not (math.isfinite(tau[b, 0]) and math.isfinite(tau[b, 1]) and math.isfinite(tau[b, 2])):
                fail_vec[b, 0], fail_vec[b, 1], fail_vec[b, 2] = tau[b, 0], tau[b, 1], tau[b, 2]
                _end(b, k, ATTITUDE_LAW, alive, end_tick, end_code)
        if single and not alive[0]:
            return False
        # 4. the recorder's fields
        for b in range(nb):
            _put(rec_state, k, b, state, 0)
            _put(rec_sp, k, b, setpoint, 0)
            _put(rec_filt, k, b, ed, 0)
            _put(rec_torque, k, b, tau, 0)
            _put(rec_cmd, k, b, cmd, 0)
            rec_sat[k, b] = saturated[b]
            if attitude_only:
                _put_head(rec_force, k, b, zero3, 3)
            else:
                _put(rec_force, k, b, force, 0)
                if rec_ref_on:
                    _put_head(rec_ref, k, b, cur_ref, 6)
            if rec_asurf_on:
                _put(rec_asurf, k, b, att_surface, 0)
            if rec_psurf_on:
                _put(rec_psurf, k, b, pos_surface, 0)
            if rec_dhat_on:
                _put(rec_dhat, k, b, p_state, 0)
            if rec_gains_on:
                _put(rec_gains, k, b, a_k1, 0)
                _put(rec_gains, k, b, a_k2, 3)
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
        health(state, cur_ref[0], cur_ref[1], cur_ref[2], not attitude_only, divergence, codes)
        any_alive = False
        for b in range(nb):
            if alive[b] and codes[b] != SANE:
                _end(b, k + 1, ROTOR_COMMAND + codes[b], alive, end_tick, end_code)
            elif alive[b]:
                any_alive = True
        if not any_alive:
            return False
    return True


#: every module whose kernels are compiled into the loop: an edit in one recompiles it
cache_depends_on(
    (_plant, _put, _put_head, _end, fly_block),
    (attitude_calculation, attitude_kernel, baselines, command_filter, ga_stsmc, mixer, position_kernel, registry, ta_smrc, trajectory)
    + (dynamics, health_codes, odometry, rotation, section_models),
)
