"""matching_preset with a per-pair preset that has no overlay for the default pair (tuned before hexrotor-tune made it)."""

from hexrotor_control.laws.params import flatten, load_ros_params, matching_preset, preset_paths


def test_a_preset_without_the_pairs_overlay_is_skipped_not_raised():
    # while config/tuned/ has no overlay for the default pair, preset_paths("tuned") raises: matching_preset must skip it
    values = flatten(load_ros_params(preset_paths("paper"), "position_node"))
    assert "paper" in matching_preset("position_node", values).split(" = ")
