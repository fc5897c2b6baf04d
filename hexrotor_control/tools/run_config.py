"""A run's configuration, resolved once at the edge: :class:`RunConfig`, :func:`resolve_run`; a campaign's, :func:`resolve_campaign`.

A command's ``--scenario``, ``--params`` and law choices become one immutable object: the
loaded scenario, the ordered parameter files, the law overrides and the validated loop
configuration. The layers below take it (or its parts) and load nothing by name; the graph's
nodes, ROS entry points, still read their own parameters.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.campaign import Flown
    from hexrotor_control.runner.campaign_spec import Campaign
    from hexrotor_sim.scenarios.schema import Scenario


@dataclass(frozen=True)
class RunConfig:
    """One run's scenario, parameter files, law overrides and loop configuration, resolved."""

    scenario: Scenario
    scenario_source: str  # the shipped name or the file it was loaded from (a bag's attached scenario file)
    params: str  # the preset name(s) or parameter file as given, or the bag's recorded parameters
    params_files: tuple[Path, ...]  # in order, each on top of the one before (``--params-file`` order)
    position_controller: str | None  # the law overrides (None: the preset's)
    attitude_controller: str | None
    loops: LoopConfig
    preset_label: str = ""  # how a bag's summary names the parameters (empty: ``params``)

    @property
    def label(self) -> str:
        """The parameters as a bag's summary names them."""
        return self.preset_label or self.params

    @property
    def position_law(self) -> str:
        """The position law flown, ``-`` for an attitude-only scenario."""
        return "-" if self.scenario.is_attitude_only else self.loops.position["controller"]

    @property
    def attitude_law(self) -> str:
        """The attitude law flown."""
        return self.loops.attitude["controller"]


def resolve_run(
    scenario: str = "helix", params: str | None = None, position_controller: str | None = None, attitude_controller: str | None = None
) -> RunConfig:
    """A command's arguments resolved once: scenario (a shipped name, a file or a bag), preset or file, law overrides.

    A bag is flown again: its attached scenario and, unless ``params`` is given, its nodes'
    recorded parameters (:func:`hexrotor_control.graph.provenance.scenario_argument`).
    Raises what the loaders raise (``ScenarioError``, ``FileNotFoundError``, ``BagError``,
    ``ValueError``) for the command to report.
    """
    from hexrotor_control.graph.provenance import scenario_argument

    source, params, label = scenario_argument(scenario, params)
    return resolve(source, params, position_controller, attitude_controller, label)


def resolve(scenario: str, params: str, position_controller: str | None = None, attitude_controller: str | None = None, preset_label: str = "") -> RunConfig:
    """A scenario (shipped name or file) and a preset or parameter file resolved, the scenario first; no bag read."""
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.laws.params import preset_paths
    from hexrotor_sim.scenarios.schema import load

    sc = load(scenario)
    files = tuple(preset_paths(params, position_controller, attitude_controller))
    loops = LoopConfig.from_files(files, position_controller, attitude_controller)
    return RunConfig(sc, scenario, params, files, position_controller, attitude_controller, loops, preset_label)


def resolve_campaign(campaign: str | Path, params: Sequence[str] | None = None) -> tuple[Campaign, list[Flown]]:
    """A campaign file (or shipped name) loaded, and each of its pairs' parameter files under each preset, resolved.

    ``params``: presets (or parameter files) flown side by side instead of the campaign's own
    (rows then carry a ``params`` column). A missing overlay is refused here, before anything flies.
    """
    from hexrotor_control.laws.params import preset_paths
    from hexrotor_control.runner.campaign_spec import load_campaign

    camp = load_campaign(campaign)
    presets = list(params) if params else [camp.spec.params]
    flown = [(preset if params else None, pair, tuple(preset_paths(preset, *pair))) for preset in presets for pair in camp.spec.pairs]
    return camp, flown
