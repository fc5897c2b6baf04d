"""The flight's health check: one compiled helper for the single vehicle, the batch and the compiled closed loop.

A flight stops when its state is not finite, when it is farther than a limit from the
reference position (when there is one), or when the vehicle is upside down, checked in that
order after each tick.
"""

from __future__ import annotations

import math

from hexrotor_sim._jit import njit

#: :func:`health`'s codes
SANE, NOT_FINITE, TOO_FAR, UPSIDE_DOWN = 0, 1, 2, 3

#: Position error from the reference (m) beyond which a flight has diverged: the runner's and the graph's sim's default
DIVERGENCE_ERROR = 50.0


@njit
def health(s, rx, ry, rz, check_ref, limit, codes):  # noqa: ANN001, ANN201
    """Each row of the states ``s`` (B, 13) checked into ``codes`` (B,).

    :data:`SANE`, :data:`NOT_FINITE`, :data:`TOO_FAR` (from ``rx, ry, rz`` by more than
    ``limit``, when ``check_ref``) or :data:`UPSIDE_DOWN`, the first that applies.
    """
    for b in range(s.shape[0]):
        code = SANE
        for i in range(13):
            if not math.isfinite(s[b, i]):
                code = NOT_FINITE
        if code == SANE and check_ref and math.sqrt((s[b, 0] - rx) ** 2 + (s[b, 1] - ry) ** 2 + (s[b, 2] - rz) ** 2) > limit:
            code = TOO_FAR
        elif code == SANE and 1.0 - 2.0 * (s[b, 6] ** 2 + s[b, 7] ** 2) < 0.0:
            code = UPSIDE_DOWN
        codes[b] = code


def reason(code: int, limit: float) -> str:
    """Why a flight stopped, for a :func:`health` code other than :data:`SANE` (``limit``: the position error's, m)."""
    return ("non-finite state", f"position error above {limit} m", "vehicle upside down")[code - 1]
