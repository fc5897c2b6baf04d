"""The graph under SROS2: one enclave per node and an access-control policy made from the graph's spec.

:func:`interfaces` lists, per node of a :class:`~hexrotor_control.tools.bringup.spec.GraphSpec`,
what it publishes, subscribes to, serves and calls: the graph's own topics and, as every
rclpy node has them, ``/rosout``, ``/parameter_events``, its parameter and type-description
services and, with ``use_sim_time``, ``/clock``. Nothing else: an intruder's topic or a node
not in the spec is refused by DDS access control. :func:`policy_xml` writes them in sros2's
policy format (``<policy version="0.2.0">``, what ``ros2 security create_permission`` and
``generate_artifacts`` take); :func:`permissions_xml` turns one enclave into the DDS
permissions document as sros2's transform does (``rt``/``rq``/``rr`` prefixes, names resolved
in the profile's namespace, ``ros_discovery_info`` allowed for Fast DDS).

Enclaves (:func:`enclave_name`): ``/hexrotor[/<namespace>]/<node>`` for each node process
(``--multi-process``, the launch file), ``.../monitor`` for the bringup's own process with
``--multi-process``, and ``.../graph`` for the one-process composition, whose one DDS
participant holds every node it composes (one profile each, in one enclave).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from hexrotor_control.tools.bringup.launch_entries import COMPOSITION, MONITOR, enclave_name

if TYPE_CHECKING:
    from hexrotor_control.tools.bringup.spec import GraphSpec


POLICY_VERSION = "0.2.0"
#: What every rclpy node serves (``start_parameter_services``, ``start_type_description_service``).
NODE_SERVICES = tuple(
    f"~/{s}"
    for s in (
        "describe_parameters",
        "get_parameter_types",
        "get_parameters",
        "get_type_description",
        "list_parameters",
        "set_parameters",
        "set_parameters_atomically",
    )
)
NODE_PUBLICATIONS = ("/rosout", "/parameter_events")
#: Topics an observer never records (the recorder's and foxglove_node's ``exclude_regex``).
UNRECORDED = ("/rosout", "/parameter_events", "recorder/ready")
DIAGNOSTICS, CLOCK, READY = "/diagnostics", "/clock", "recorder/ready"
_SPLIT = ("command/attitude", "command/thrust")
_POSITION_DEBUG = tuple(f"debug/position/{k}" for k in ("sliding_surface", "disturbance_estimate", "force"))
_ATTITUDE_DEBUG = tuple(f"debug/attitude/{k}" for k in ("sliding_surface", "k1", "k2", "torque", "euler", "setpoint"))


@dataclass(frozen=True)
class Interface:
    """What one node does on the wire, as ROS names (relative to its namespace, absolute, or ``~/`` private)."""

    publish: tuple[str, ...] = ()
    subscribe: tuple[str, ...] = ()
    reply: tuple[str, ...] = NODE_SERVICES  # services it serves
    request: tuple[str, ...] = ()  # services it calls

    def resolved(self, namespace: str, node: str) -> dict[str, set[str]]:
        """Each kind's fully qualified names (:func:`resolve`)."""
        kinds = ("publish", "subscribe", "reply", "request")
        return {k: {resolve(name, namespace, node) for name in getattr(self, k)} for k in kinds}


def resolve(name: str, namespace: str, node: str) -> str:
    """A ROS name's fully qualified form: absolute as is, ``~/x`` under the node, else under the namespace."""
    ns = "/" + namespace.strip("/") if namespace.strip("/") else ""
    if name.startswith("/"):
        return name
    if name.startswith("~"):
        return f"{ns}/{node}{name[1:]}"
    return f"{ns}/{name}"


def _sorted(names: set[str]) -> tuple[str, ...]:
    return tuple(sorted(names))


def interfaces(spec: GraphSpec, monitor: bool | None = None) -> dict[str, Interface]:
    """Every node of ``spec`` (:meth:`~GraphSpec.nodes`) and, with ``monitor`` (default: ``spec.monitor``), the bringup's monitor."""
    from hexrotor_control.tools.bringup.spec import FOXGLOVE, RECORDER

    sc = spec.loaded_scenario()
    attitude_only = sc.is_attitude_only
    node_pub = NODE_PUBLICATIONS
    out: dict[str, Interface] = {}
    sim_sub = ("command/motor_speed", READY, *(_SPLIT if sc.plant.model == "point_mass_ideal_attitude" else ()))
    sim_pub = ("odometry", DIAGNOSTICS, *((CLOCK,) if spec.publish_clock else ()))
    out["sim_node"] = Interface(publish=(*node_pub, *sim_pub), subscribe=sim_sub)
    reference = _SPLIT if attitude_only else ("command/trajectory", "reference_path")
    out["trajectory_node"] = Interface(publish=(*node_pub, DIAGNOSTICS, *reference), subscribe=(CLOCK, "odometry", "command/pose"))
    if not attitude_only:
        sub = (CLOCK, "odometry", "command/trajectory")
        out["position_node"] = Interface(publish=(*node_pub, DIAGNOSTICS, *_SPLIT, *_POSITION_DEBUG), subscribe=sub)
    sub = (CLOCK, "odometry", *_SPLIT)
    out["attitude_node"] = Interface(publish=(*node_pub, DIAGNOSTICS, "command/motor_speed", *_ATTITUDE_DEBUG), subscribe=sub)
    graph_topics = {t for i in out.values() for t in i.publish if t not in UNRECORDED} | {"command/pose"}
    if spec.monitor if monitor is None else monitor:
        from hexrotor_control.graph.nodes.monitor import TOPICS

        out[MONITOR] = Interface(publish=(*node_pub, READY), subscribe=(CLOCK, DIAGNOSTICS, "reference_path", *TOPICS))
    if RECORDER in spec.nodes():
        # it records every topic the graph publishes and stores each node's parameters
        nodes = [n for n in out if n != RECORDER] + ([FOXGLOVE] if spec.foxglove is not None else [])
        calls = tuple(f"{n}/{s}" for n in nodes for s in ("get_parameters", "list_parameters"))
        out[RECORDER] = Interface(publish=(*node_pub, READY), subscribe=_sorted(graph_topics | {CLOCK}), request=calls)
    if spec.foxglove is not None:
        out[FOXGLOVE] = Interface(publish=node_pub, subscribe=_sorted(graph_topics))
    return out


def enclaves(spec: GraphSpec, composed: tuple[str, ...] | None = None) -> dict[str, dict[str, Interface]]:
    """Enclave name -> {node: interface}: one enclave per node process, the monitor's, and the composition's.

    ``composed``: the nodes the one-process composition holds (default: every node of the
    spec but the recorder, which runs in a process of its own, and the monitor).
    """
    from hexrotor_control.tools.bringup.spec import RECORDER

    ifs = interfaces(spec, monitor=True)
    out = {enclave_name(spec.namespace, node): {node: i} for node, i in ifs.items()}
    inside = composed if composed is not None else tuple(n for n in ifs if n != RECORDER)
    out[enclave_name(spec.namespace, COMPOSITION)] = {n: ifs[n] for n in inside}
    return out


def policy_xml(spec: GraphSpec, composed: tuple[str, ...] | None = None) -> str:
    """The graph's access-control policy in sros2's format (:func:`enclaves`), as text."""
    ns = "/" + spec.namespace.strip("/")
    root = ET.Element("policy", version=POLICY_VERSION)
    encs = ET.SubElement(root, "enclaves")
    for name, nodes in enclaves(spec, composed).items():
        profiles = ET.SubElement(ET.SubElement(encs, "enclave", path=name), "profiles")
        for node, i in nodes.items():
            profile = ET.SubElement(profiles, "profile", ns=ns.rstrip("/") or "/", node=node)
            for tag, item, attr, names in (
                ("topics", "topic", "publish", i.publish),
                ("topics", "topic", "subscribe", i.subscribe),
                ("services", "service", "reply", i.reply),
                ("services", "service", "request", i.request),
            ):
                if names:
                    group = ET.SubElement(profile, tag, {attr: "ALLOW"})
                    for n in sorted(names):
                        ET.SubElement(group, item).text = n
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def read_policy(path: Path) -> dict[str, dict[tuple[str, str], Interface]]:
    """A policy file (sros2's format, no ``xi:include``): enclave -> {(ns, node): interface}; a wrong structure is a ``ValueError``."""
    root = ET.parse(path).getroot()
    check_policy(root)
    out: dict[str, dict[tuple[str, str], Interface]] = {}
    for enc in root.find("enclaves"):
        profiles: dict[tuple[str, str], Interface] = {}
        for profile in enc.find("profiles").findall("profile"):
            got: dict[str, list[str]] = {"publish": [], "subscribe": [], "reply": [], "request": []}
            for group in profile:
                for attr, value in group.attrib.items():
                    if value == "ALLOW":
                        got[attr] += [e.text.strip() for e in group]
            profiles[(profile.get("ns"), profile.get("node"))] = Interface(**{k: tuple(v) for k, v in got.items()})
        out[enc.get("path")] = profiles
    return out


#: sros2's policy.xsd, as element -> (attributes allowed, children allowed); attribute values ALLOW/DENY but path, ns, node, version.
POLICY_SCHEMA = {
    "policy": ({"version"}, {"enclaves"}),
    "enclaves": (set(), {"enclave"}),
    "enclave": ({"path"}, {"profiles"}),
    "profiles": ({"type"}, {"profile", "metadata"}),
    "profile": ({"ns", "node"}, {"topics", "services", "actions"}),
    "topics": ({"publish", "subscribe"}, {"topic"}),
    "services": ({"reply", "request"}, {"service"}),
    "actions": ({"call", "execute"}, {"action"}),
}
_REQUIRED = {"policy": {"version"}, "enclave": {"path"}, "profile": {"ns", "node"}}
_NAMED = {"policy", "enclave", "profile"}  # attributes that are names, not ALLOW/DENY


def check_policy(root: ET.Element) -> None:
    """Raise ``ValueError`` unless ``root`` has the structure of sros2's ``policy.xsd`` (elements, attributes, values, one or more of each list)."""

    def walk(e: ET.Element, where: str) -> None:
        here = f"{where}/{e.tag}"
        if e.tag in ("topic", "service", "action"):
            if len(e) or not (e.text or "").strip():
                raise ValueError(f"{here}: a name, and only a name")
            return
        if e.tag not in POLICY_SCHEMA:
            raise ValueError(f"{here}: not an element of the policy format")
        attrs, children = POLICY_SCHEMA[e.tag]
        if set(e.attrib) - attrs or _REQUIRED.get(e.tag, set()) - set(e.attrib):
            raise ValueError(f"{here}: attributes {sorted(e.attrib)}, expected {sorted(attrs)}")
        if e.tag not in _NAMED and any(v not in ("ALLOW", "DENY") for v in e.attrib.values()):
            raise ValueError(f"{here}: a rule is ALLOW or DENY")
        if e.tag == "policy" and e.get("version") != POLICY_VERSION:
            raise ValueError(f"{here}: version {e.get('version')}, expected {POLICY_VERSION}")
        if e.tag not in ("profile",) and not len(e):
            raise ValueError(f"{here}: empty")
        if e.tag == "profiles" and not e.findall("profile"):
            raise ValueError(f"{here}: no profile")
        for child in e:
            if child.tag not in children:
                raise ValueError(f"{here}: {child.tag} not allowed here")
            walk(child, here)

    walk(root, "")


def permissions_xml(policy: dict[str, dict[tuple[str, str], Interface]], enclave: str, domain_id: int, validity: tuple[str, str]) -> str:
    """The DDS permissions document of one enclave of ``policy`` (:func:`read_policy`), as sros2's ``permissions.xsl`` writes it.

    Topics become ``rt<name>``, a served service ``rr<name>Reply`` published and
    ``rq<name>Request`` subscribed (a called one the other way round); ``ros_discovery_info``
    is allowed both ways (rmw_fastrtps's graph topic). ``validity``: the identity
    certificate's dates, ISO 8601.
    """
    pub: set[str] = set()
    sub: set[str] = set()
    for (ns, node), i in policy[enclave].items():
        names = i.resolved(ns, node)
        pub |= {f"rt{n}" for n in names["publish"]} | {f"rr{n}Reply" for n in names["reply"]} | {f"rq{n}Request" for n in names["request"]}
        sub |= {f"rt{n}" for n in names["subscribe"]} | {f"rq{n}Request" for n in names["reply"]} | {f"rr{n}Reply" for n in names["request"]}
    dds = ET.Element(
        "dds",
        {
            "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
            "xsi:noNamespaceSchemaLocation": "http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd",
        },
    )
    grant = ET.SubElement(ET.SubElement(dds, "permissions"), "grant", name=enclave)
    ET.SubElement(grant, "subject_name").text = f"CN={enclave}"
    valid = ET.SubElement(grant, "validity")
    ET.SubElement(valid, "not_before").text, ET.SubElement(valid, "not_after").text = validity
    for names in ({"pub": pub, "sub": sub}, {"pub": {"ros_discovery_info"}, "sub": {"ros_discovery_info"}}):
        rule = ET.SubElement(grant, "allow_rule")
        ET.SubElement(ET.SubElement(rule, "domains"), "id").text = str(domain_id)
        for tag, key in (("publish", "pub"), ("subscribe", "sub")):
            if names[key]:
                topics = ET.SubElement(ET.SubElement(rule, tag), "topics")
                for n in sorted(names[key]):
                    ET.SubElement(topics, "topic").text = n
    ET.SubElement(grant, "default").text = "DENY"
    ET.indent(dds)
    return ET.tostring(dds, encoding="unicode") + "\n"


def governance_xml(domain_id: int) -> str:
    """sros2's default governance for ``domain_id``: authenticated participants only, discovery and data encrypted, read and write access controlled."""
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id>{int(domain_id)}</id>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
"""
