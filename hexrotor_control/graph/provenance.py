"""What made a bag, written into it and read back: a bag that describes itself.

The recorder stores, in the MCAP file, as soon as it knows them (metadata records and
attachments go outside the chunks, straight to disk, so they survive a SIGKILL and
``hexrotor-bag recover`` keeps them):

=================================  ===================  =========================================
name                               kind                 holds
=================================  ===================  =========================================
``hexrotor``                       metadata record      the summary: scenario, controller pair,
                                                        preset, version, git commit, library
                                                        versions, command line, host (also
                                                        ``metadata.yaml``'s ``custom_data``)
``provenance``                     metadata record      the same and the machine in full
``scenario/<name>.yaml``           attachment (YAML)    the scenario file as loaded, byte for byte
``parameters/<node>.yaml``         attachment (YAML)    a node's parameters as it resolved them
                                                        (asked over its parameter services), as a
                                                        ROS ``--params-file``
``parameters <node>``              metadata record      the same, one value per key (for viewers)
=================================  ===================  =========================================

Reading them back (:func:`read_origin`) is what lets ``hexrotor-analyze BAG`` work on a bag
alone, and ``--scenario BAG`` re-fly it (:func:`reflight`). Nothing here imports ROS.
"""

from __future__ import annotations

import atexit
import functools
import os
import platform
import shlex
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from importlib import metadata as importlib_metadata
from pathlib import Path

import yaml

from hexrotor_control.graph.bag import SUMMARY_RECORD, BagError
from hexrotor_control.graph.bag_read import bag_records
from hexrotor_control.laws.params import DEFAULT_PRESET, flatten, nest
from hexrotor_sim.scenarios.schema import Scenario, ScenarioError, from_dict, load

PROVENANCE_RECORD = "provenance"
SCENARIO_PREFIX = "scenario/"
PARAMETERS_PREFIX = "parameters/"
PARAMETERS_RECORD_PREFIX = "parameters "
YAML_MEDIA_TYPE = "application/yaml"
#: Parameters a bringup sets per run (wiring, not the flight): not carried into a re-flight.
WIRING_PARAMETERS = frozenset(
    {"scenario", "lockstep", "stats_file", "observers", "viewers", "min_subscribers", "exit_at_end", "use_sim_time", "start_type_description_service"}
)
#: Libraries whose versions a bag records.
LIBRARIES = ("numpy", "numba", "scipy", "rclpy", "mcap", "pydantic")


# ----------------------------------------------------------------- recording
@functools.lru_cache(maxsize=1)
def _distributions() -> dict[str, list[str]]:
    """Top-level module -> the distributions that provide it, read once: it scans every installed package (about 0.1 s)."""
    try:
        return importlib_metadata.packages_distributions()
    except Exception:  # noqa: BLE001 - broken metadata of some other package
        return {}


def version_of(module: str) -> str:
    """Installed version of the distribution that provides ``module`` ("unknown" when none says)."""
    dists = _distributions().get(module) or [module]
    for d in dists:
        try:
            return importlib_metadata.version(d)
        except importlib_metadata.PackageNotFoundError:
            continue
    mod = sys.modules.get(module)
    return str(getattr(mod, "__version__", "unknown"))


def git_commit(where: Path | None = None) -> str:
    """Commit of the git checkout this package runs from (``+dirty`` with local changes), "unknown" outside one."""
    where = where or Path(__file__).resolve().parent
    try:
        git = ["git", "-C", str(where)]
        head = subprocess.run([*git, "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5, check=True).stdout.strip()
        dirty = subprocess.run([*git, "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return f"{head}+dirty" if dirty else head or "unknown"


def machine() -> dict[str, str]:
    """The machine a bag was recorded on."""
    return {
        "host": platform.node(),
        "os": platform.platform(),
        "cpu": platform.machine(),
        "cpus": str(os.cpu_count()),
        "python": platform.python_version(),
    }


def provenance(command_line: list[str] | str | None = None) -> dict[str, str]:
    """Version, git commit, library versions, command line and machine, as strings."""
    if command_line is None:
        command_line = sys.argv
    cmd = command_line if isinstance(command_line, str) else shlex.join(command_line)
    out = {"hexrotor_version": version_of("hexrotor_control"), "git_commit": git_commit(), "command_line": cmd}
    out.update({f"{lib}_version": version_of(lib) for lib in LIBRARIES})
    out.update(machine())
    return out


def scenario_source(name_or_path: str) -> tuple[Scenario, str, str]:
    """A scenario as the graph loads it, its file's text and the attachment name (``scenario/<file name>``)."""
    sc = load(name_or_path)
    path = resolve_scenario(name_or_path)
    return sc, path.read_text(encoding="utf-8"), f"{SCENARIO_PREFIX}{path.name}"


def resolve_scenario(name_or_path: str) -> Path:
    """The file :func:`hexrotor_sim.scenarios.schema.load` reads for ``name_or_path``."""
    from hexrotor_sim.scenarios.schema import scenario_file

    return scenario_file(name_or_path)


def parameters_file(node: str, values: dict[str, object]) -> str:
    """A node's parameters as a ROS ``--params-file`` (``/**/<node name>``, nested groups)."""
    name = node.rsplit("/", 1)[-1]
    return yaml.safe_dump({f"/**/{name}": {"ros__parameters": nest(dict(sorted(values.items())))}}, sort_keys=False)


def parameters_record(values: dict[str, object]) -> dict[str, str]:
    """A node's parameters as a metadata map (each value in YAML flow style)."""
    return {k: yaml.safe_dump(v, default_flow_style=True).strip().removesuffix("\n...").strip() for k, v in sorted(values.items())}


# ------------------------------------------------------------------- reading
@dataclass
class BagOrigin:
    """What made a bag, as read back from it."""

    path: Path
    summary: dict[str, str] = field(default_factory=dict)
    provenance: dict[str, str] = field(default_factory=dict)
    scenario_name: str | None = None  # attachment name, scenario/<file>
    scenario_text: str | None = None
    parameters: dict[str, dict[str, object]] = field(default_factory=dict)  # node -> values
    metadata: list[tuple[str, dict[str, str]]] = field(default_factory=list)
    attachments: list[tuple[str, str, int]] = field(default_factory=list)  # name, media type, bytes

    def scenario(self) -> Scenario:
        """The bag's scenario: the attached file, or (bags recorded before there was one) the shipped scenario it names."""
        if self.scenario_text is not None:
            try:
                data = yaml.safe_load(self.scenario_text)
            except yaml.YAMLError as exc:
                raise BagError(f"{self.path}: attached {self.scenario_name} is not valid YAML: {exc}") from None
            try:
                return from_dict(data, f"{self.scenario_name} in {self.path}")
            except ScenarioError as exc:
                raise BagError(str(exc)) from None
        name = self.summary.get("scenario")
        if not name:
            raise BagError(f"{self.path} carries no scenario (no {SCENARIO_PREFIX}* attachment, no scenario in its summary)")
        try:
            return load(name)
        except ScenarioError as exc:
            raise BagError(f"{self.path}: the bag carries no scenario file and its scenario {name!r} cannot be loaded: {exc}") from None

    def node_parameters(self, node: str) -> dict[str, object] | None:
        """Parameters of the node named ``node`` (any namespace), None when the bag has none."""
        for fqn, values in self.parameters.items():
            if fqn.rsplit("/", 1)[-1] == node:
                return values
        return None


def is_bag(path: str | Path) -> bool:
    """True for a bag directory (metadata.yaml or an .mcap file inside) or an .mcap file."""
    p = Path(path)
    if p.is_file():
        return p.suffix == ".mcap"
    return p.is_dir() and ((p / "metadata.yaml").exists() or any(p.glob("*.mcap")))


def read_origin(bag: str | Path) -> BagOrigin:
    """Read what made a bag (see the module docstring); missing pieces are left empty."""
    bag = Path(bag)
    metas, atts = bag_records(bag)
    out = BagOrigin(bag, metadata=metas, attachments=[(n, t, len(d)) for n, t, d in atts])
    for name, data in metas:
        if name == SUMMARY_RECORD:
            out.summary.update(data)
        elif name == PROVENANCE_RECORD:
            out.provenance.update(data)
    for name, _, data in atts:
        if name.startswith(SCENARIO_PREFIX) and out.scenario_text is None:
            out.scenario_name, out.scenario_text = name, data.decode("utf-8")
        elif name.startswith(PARAMETERS_PREFIX):
            node = "/" + name.removeprefix(PARAMETERS_PREFIX).removesuffix(".yaml").strip("/")
            tree = yaml.safe_load(data) or {}
            values = next(iter(tree.values()), {}).get("ros__parameters", {}) if tree else {}
            out.parameters[node] = flatten(values)
    if not out.summary and (bag / "metadata.yaml").exists():  # bags recorded before the summary record
        from hexrotor_control.graph.bag_read import read_metadata

        out.summary.update(read_metadata(bag).custom)
    return out


@dataclass
class Reflight:
    """A bag's scenario and parameters written out as files, to fly them again."""

    origin: BagOrigin
    scenario: str  # path of the scenario file
    params: str | None  # path of a ROS params file with every recorded node's parameters, None without any
    folder: Path


def reflight(bag: str | Path, folder: str | Path | None = None) -> Reflight:
    """Write a bag's scenario file and its nodes' parameters into ``folder`` (a new temporary one by default).

    The parameters file has one ``/**/<node>`` entry per recorded node, the bringup's wiring
    (:data:`WIRING_PARAMETERS`) left out; pass it as the preset (``--params``), and the
    controller pair, gains, rates and limits are the bag's.
    """
    origin = read_origin(bag)
    if origin.scenario_text is None and not origin.summary.get("scenario"):
        raise BagError(f"{bag} carries no scenario to fly again")
    folder = Path(folder) if folder is not None else Path(tempfile.mkdtemp(prefix="hexrotor-reflight-"))
    folder.mkdir(parents=True, exist_ok=True)
    sc = origin.scenario()
    path = folder / (Path(origin.scenario_name).name if origin.scenario_name else f"{sc.name}.yaml")
    if origin.scenario_text is not None:
        path.write_text(origin.scenario_text, encoding="utf-8")
    else:
        path.write_text(resolve_scenario(origin.summary["scenario"]).read_text(encoding="utf-8"), encoding="utf-8")
    params = None
    if origin.parameters:
        doc: dict[str, object] = {}
        for node, values in sorted(origin.parameters.items()):
            kept = {k: v for k, v in values.items() if k not in WIRING_PARAMETERS}
            doc.update(yaml.safe_load(parameters_file(node, kept)))
        params_path = folder / "parameters.yaml"
        params_path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
        params = str(params_path)
    return Reflight(origin, str(path), params, folder)


def scenario_argument(scenario: str, params: str | None) -> tuple[str, str, str]:
    """``--scenario`` and ``--params`` as the graph and the runner take them: ``(scenario, params, preset label)``.

    What every command that takes ``--scenario`` does with it. A bag is flown again: its
    attached scenario file and, unless ``params`` is given, its nodes' recorded parameters
    (:func:`reflight`; the files live until the process exits). A name or a file is passed
    on as it is; ``params`` defaults to the default preset.
    """
    if not is_bag(scenario):
        return scenario, params or DEFAULT_PRESET, ""
    flight = reflight(scenario)
    atexit.register(shutil.rmtree, flight.folder, ignore_errors=True)
    if params is not None or flight.params is None:
        return flight.scenario, params or DEFAULT_PRESET, ""
    label = flight.origin.summary.get("params", "")
    return flight.scenario, flight.params, f"{label} (the parameters of {Path(scenario).name})" if label else f"the parameters of {Path(scenario).name}"


def describe(origin: BagOrigin) -> str:
    """What :func:`read_origin` found, as ``hexrotor-bag info`` prints it."""
    lines = [f"metadata records: {len(origin.metadata)}"]
    for name, data in origin.metadata:
        lines.append(f"  {name}: {len(data)} entries")
        if name in (SUMMARY_RECORD, PROVENANCE_RECORD):
            lines += [f"    {k}: {v}" for k, v in data.items()]
    lines.append(f"attachments: {len(origin.attachments)}")
    lines += [f"  {n} ({t}, {size} bytes)" for n, t, size in origin.attachments]
    return "\n".join(lines)
