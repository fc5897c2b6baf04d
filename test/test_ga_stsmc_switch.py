"""GA-STSMC's k1 switching condition (eq. 36): on |s| (our reading, the default) or on |e| (as printed)."""

import numpy as np
import pytest

from hexrotor_control.laws.ga_stsmc import GaStsmc


@pytest.mark.parametrize("switch,grows", [("s", [True, True, False]), ("e", [False, True, False])])
def test_k1_grows_where_the_chosen_signal_is_above_delta(switch, grows):
    law = GaStsmc({"k1_switch": switch, "delta": 0.01, "gamma1": 4.0})
    eta_d = np.zeros(3)
    # roll: on the setpoint but moving (e = 0, s = 1); pitch: off it (e = 0.1, s = c3 e = 0.5); yaw: at rest on it (e = s = 0)
    law.update(0.004, np.array([0.0, 0.1, 0.0]), np.array([1.0, 0.0, 0.0]), eta_d, eta_d, eta_d)
    np.testing.assert_allclose(law.k1, np.where(grows, 2.0 + 4.0 * 0.004, 2.0), rtol=0, atol=1e-15)


def test_the_default_is_our_reading():
    assert GaStsmc().switch_on_e is False
