"""Secure mode: the SROS2 policy made from the graph spec, the keystore, the enclaves, and what the PyPI Fast DDS does with them."""

import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

pytest.importorskip("rclpy")  # the monitor's topics come from its node module
from hexrotor_control.tools.bringup.security_policy import (  # noqa: E402
    check_policy,
    enclave_name,
    interfaces,
    permissions_xml,
    policy_xml,
    read_policy,
)
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402

COMMON_PUB = {"/rosout", "/parameter_events"}
SERVICES = ("describe_parameters", "get_parameter_types", "get_parameters", "get_type_description", "list_parameters")
SERVICES += ("set_parameters", "set_parameters_atomically")
ATT_DEBUG = {f"debug/attitude/{k}" for k in ("sliding_surface", "k1", "k2", "torque", "euler", "setpoint")}
POS_DEBUG = {f"debug/position/{k}" for k in ("sliding_surface", "disturbance_estimate", "force")}
# the graph's contract (docs/topics.md), written out: node -> (publishes, subscribes), names as the nodes use them
HELIX = {
    "sim_node": ({"odometry", "/clock", "/diagnostics"}, {"command/motor_speed", "recorder/ready"}),
    "trajectory_node": ({"command/trajectory", "reference_path", "/diagnostics"}, {"odometry", "command/pose", "/clock"}),
    "position_node": ({"command/attitude", "command/thrust", "/diagnostics", *POS_DEBUG}, {"odometry", "command/trajectory", "/clock"}),
    "attitude_node": ({"command/motor_speed", "/diagnostics", *ATT_DEBUG}, {"odometry", "command/attitude", "command/thrust", "/clock"}),
}
ATTITUDE = {
    "sim_node": HELIX["sim_node"],
    "trajectory_node": ({"command/attitude", "command/thrust", "/diagnostics"}, {"odometry", "command/pose", "/clock"}),
    "attitude_node": HELIX["attitude_node"],
}


def full(names, ns):
    return {n if n.startswith("/") else f"{ns}/{n}" for n in names}


def grants(policy_file):
    """Enclave -> {(ns, node): {kind: fully qualified names}} of a written policy."""
    return {enc: {key: i.resolved(*key) for key, i in profiles.items()} for enc, profiles in read_policy(policy_file).items()}


@pytest.mark.parametrize("scenario, contract, ns", [("helix", HELIX, "/uav1"), ("attitude", ATTITUDE, ""), ("helix", HELIX, "")])
def test_policy_lists_exactly_each_nodes_own_topics(scenario, contract, ns, tmp_path):
    spec = GraphSpec(scenario, namespace=ns, monitor=False)
    path = tmp_path / "policy.xml"
    path.write_text(policy_xml(spec))
    got = grants(path)
    for node, (pub, sub) in contract.items():
        (((key), kinds),) = got[enclave_name(ns, node)].items()
        assert key == (ns or "/", node)
        assert kinds["publish"] == full(pub, ns) | COMMON_PUB, node
        assert kinds["subscribe"] == full(sub, ns), node
        assert kinds["reply"] == {f"{ns}/{node}/{s}" for s in SERVICES}, node
        assert kinds["request"] == set(), node
    assert set(got) == {enclave_name(ns, n) for n in [*contract, "monitor", "graph"]}
    # the composition's one participant holds every node's profile, and nothing more
    composed = got[enclave_name(ns, "graph")]
    assert {k: v for k, v in composed.items() if k[1] != "monitor"} == {k: v for n in contract for k, v in got[enclave_name(ns, n)].items()}
    if scenario == "attitude":
        assert enclave_name(ns, "position_node") not in got


def test_recorder_and_monitor_hear_only_the_graphs_topics(tmp_path):
    spec = GraphSpec(namespace="uav1", record=str(tmp_path))
    path = tmp_path / "policy.xml"
    path.write_text(policy_xml(spec))
    got = grants(path)
    (rec,) = got[enclave_name("uav1", "recorder_node")].values()
    published = set().union(*(full(pub, "/uav1") for pub, _ in HELIX.values()))
    assert rec["subscribe"] == published | {"/uav1/command/pose"}  # what the graph publishes, and a user's goal
    assert rec["publish"] == COMMON_PUB | {"/uav1/recorder/ready"}
    assert rec["request"] == {f"/uav1/{n}/{s}" for n in [*HELIX, "monitor"] for s in ("get_parameters", "list_parameters")}
    (mon,) = got[enclave_name("uav1", "monitor")].values()
    assert mon["subscribe"] <= published and mon["publish"] == rec["publish"]
    assert "recorder_node" not in {node for _, node in got[enclave_name("uav1", "graph")]}  # it runs in a process of its own


def test_policy_has_the_structure_sros2_reads(tmp_path):
    text = policy_xml(GraphSpec(namespace="uav1", record=str(tmp_path), foxglove=0))
    root = ET.fromstring(text)  # well-formed
    check_policy(root)
    assert root.tag == "policy" and root.get("version") == "0.2.0"
    for enc in root.find("enclaves"):
        assert enc.tag == "enclave" and enc.get("path").startswith("/hexrotor/uav1/")
        (profiles,) = enc
        for profile in profiles:
            assert profile.tag == "profile" and profile.get("ns") == "/uav1" and profile.get("node")
            for group in profile:
                assert group.tag in ("topics", "services") and set(group.attrib.values()) == {"ALLOW"}
                assert {e.tag for e in group} == {"topic" if group.tag == "topics" else "service"}
    for broken in (
        text.replace('version="0.2.0"', 'version="0.1.0"'),
        text.replace("<topics publish=", "<topicz publish=", 1).replace("</topics>", "</topicz>", 1),
        text.replace('publish="ALLOW"', 'publish="YES"', 1),
        text.replace('node="sim_node"', "", 1),
        '<policy version="0.2.0"><enclaves/></policy>',
    ):
        with pytest.raises(ValueError):
            check_policy(ET.fromstring(broken))


def test_permissions_are_what_sros2s_transform_writes(tmp_path):
    path = tmp_path / "policy.xml"
    path.write_text(policy_xml(GraphSpec(namespace="uav1", monitor=False)))
    doc = ET.fromstring(permissions_xml(read_policy(path), "/hexrotor/uav1/sim_node", 42, ("2026-01-01T00:00:00", "2036-01-01T00:00:00")))
    (grant,) = doc.find("permissions")
    assert grant.get("name") == "/hexrotor/uav1/sim_node" and grant.findtext("subject_name") == "CN=/hexrotor/uav1/sim_node"
    assert grant.findtext("default") == "DENY" and grant.findtext("validity/not_before") == "2026-01-01T00:00:00"
    rule, discovery = grant.findall("allow_rule")
    assert {e.text for e in rule.iter("id")} == {"42"}
    pub, sub = ({t.text for t in rule.find(k).iter("topic")} for k in ("publish", "subscribe"))
    assert {"rt/uav1/odometry", "rt/clock", "rt/diagnostics", "rt/rosout", "rr/uav1/sim_node/get_parametersReply"} <= pub
    assert {"rt/uav1/command/motor_speed", "rt/uav1/recorder/ready", "rq/uav1/sim_node/get_parametersRequest"} <= sub
    assert not any("command/attitude" in t for t in pub | sub)  # no one else's topic
    assert {t.text for t in discovery.iter("topic")} == {"ros_discovery_info"}


def test_bringup_and_composition_pass_the_enclaves(tmp_path):
    spec = GraphSpec(namespace="uav1", record=str(tmp_path))
    for node in spec.nodes():
        args = spec.ros_args(node)
        assert args[args.index("--enclave") + 1] == f"/hexrotor/uav1/{node}"
        assert "--enclave" not in spec.ros_args(node, enclave=False)  # a composed node: its process's context has the enclave
    assert spec.context_args("graph")[1:] == ["--ros-args", "--enclave", "/hexrotor/uav1/graph"]
    assert GraphSpec().context_args("monitor")[-1] == "/hexrotor/monitor"


def test_write_policy_command(tmp_path, capsys):
    from hexrotor_control.tools.cli.bringup import main

    out = tmp_path / "p.xml"
    assert main(["--write-policy", str(out), "--namespace", "uav1", "--record", str(tmp_path / "bags"), "--recorder-in-process"]) == 0
    assert f"policy: {out}" in capsys.readouterr().out
    got = grants(out)
    assert set(got) == {f"/hexrotor/uav1/{n}" for n in [*HELIX, "recorder_node", "monitor", "graph"]}
    assert {node for _, node in got["/hexrotor/uav1/graph"]} == {*HELIX, "recorder_node", "monitor"}
    assert not (tmp_path / "bags").exists()  # nothing flown


@pytest.fixture(scope="module")
def keystore(tmp_path_factory):
    if shutil.which("openssl") is None:
        pytest.skip("no openssl command")
    from hexrotor_control.tools.bringup.keystore import generate_artifacts

    root = tmp_path_factory.mktemp("sros2")
    policy = root / "policy.xml"
    policy.write_text(policy_xml(GraphSpec(scenario="attitude")))
    return root / "keystore", generate_artifacts(root / "keystore", policy, 0)


def test_keystore_has_sros2s_layout_and_verifies(keystore):
    from hexrotor_control.tools.bringup.keystore import verify

    ks, names = keystore
    assert names == ["/hexrotor/sim_node", "/hexrotor/trajectory_node", "/hexrotor/attitude_node", "/hexrotor/monitor", "/hexrotor/graph"]
    for d in ("public/ca.cert.pem", "public/identity_ca.cert.pem", "public/permissions_ca.cert.pem", "private/ca.key.pem", "enclaves/governance.p7s"):
        assert (ks / d).is_file(), d
    for name in names:
        folder = ks / "enclaves" / name.strip("/")
        for f in ("cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"):
            assert (folder / f).is_file(), (name, f)
        assert verify(ks, name)[0].endswith(": OK")
        subject = subprocess.run(["openssl", "x509", "-in", str(folder / "cert.pem"), "-noout", "-subject"], capture_output=True, text=True).stdout
        assert subject.strip().replace(" ", "") == f"subject=CN={name}"


def test_secure_mode_as_far_as_this_machine_allows(processes, tmp_path):
    # with the PyPI wheels (built without DDS Security: docs/ros.md, secure mode) a participant in
    # Enforce mode with a valid enclave is refused at creation, and a node process says so; where
    # the middleware has its plugins (a ROS machine), the graph flies in Enforce mode instead
    if shutil.which("openssl") is None:
        pytest.skip("no openssl command")
    from hexrotor_control.tools.bringup.keystore import generate_artifacts

    policy = tmp_path / "policy.xml"
    policy.write_text(policy_xml(GraphSpec(scenario="attitude")))
    generate_artifacts(tmp_path / "keystore", policy, processes.domain_id)
    env = processes.env(ROS_SECURITY_ENABLE="true", ROS_SECURITY_STRATEGY="Enforce", ROS_SECURITY_KEYSTORE=str(tmp_path / "keystore"))
    probe = "import rclpy; rclpy.init(args=['x', '--ros-args', '--enclave', '/hexrotor/sim_node']); rclpy.create_node('sim_node'); print('created')"
    done = processes.run([sys.executable, "-c", probe], env=env)
    assert "Found security directory" in done.stderr  # rcl found the enclave: the keystore is accepted up to the middleware
    if "doesn't have the security libraries" in done.stderr:
        assert "created" not in done.stdout
        cmd = [sys.executable, "-m", "hexrotor_control.graph.nodes.sim_node", "--ros-args", "--enclave", "/hexrotor/sim_node", "-p", "scenario:=attitude"]
        node = processes.run(cmd, timeout=120, env=env)
        assert "[ERROR] cannot start: error creating node: This Fast DDS version doesn't have the security libraries" in node.stderr, node.stderr
        assert node.returncode == 2 and "Traceback" not in node.stderr
        return
    assert "created" in done.stdout, done.stderr
    args = [sys.executable, "-m", "hexrotor_control.tools.cli.bringup", "--multi-process", "--scenario", "attitude", "--domain-id", str(processes.domain_id)]
    flight = processes.run(args, timeout=600, env=env)
    assert flight.returncode == 0 and "| ok |" in flight.stdout, flight.stdout + flight.stderr


@pytest.mark.slow
def test_policy_is_what_the_live_graph_does(ros_context, tmp_path):
    # every node's publishers, subscriptions, services and clients, read from the ROS graph
    # after a flight under a namespace, against the policy made from the same spec
    from hexrotor_control.tools.bringup.composed import InProcessGraph

    pytest.importorskip("foxglove")
    spec = GraphSpec(namespace="uav1", record=str(tmp_path), foxglove=0)
    graph = InProcessGraph([spec], ros_context, "events")
    try:
        assert graph.spin_until_done(timeout=300)
        ask = graph.nodes[0]
        live = {}
        for n in graph.nodes:
            name, ns = n.get_name(), n.get_namespace()
            kinds = (
                ("publish", ask.get_publisher_names_and_types_by_node),
                ("subscribe", ask.get_subscriber_names_and_types_by_node),
                ("reply", ask.get_service_names_and_types_by_node),
                ("request", ask.get_client_names_and_types_by_node),
            )
            live[name] = {k: {t for t, _ in f(name, ns)} for k, f in kinds}
    finally:
        graph.close()
    policy = {node: i.resolved("/uav1", node) for node, i in interfaces(spec).items()}
    assert set(live) == set(policy) == {*HELIX, "recorder_node", "monitor", "foxglove_node"}
    for node, kinds in live.items():
        want = policy[node]
        if node in ("recorder_node", "foxglove_node"):  # they subscribe to what has a publisher: no one sent a goal
            want = {**want, "subscribe": want["subscribe"] - {"/uav1/command/pose"}}
        assert kinds == want, node


def _rules(dds):
    """A permissions document's grants as sets (sros2 orders topics by group, this module by name: the same grants)."""
    out = {}
    for grant in dds.find("permissions"):
        rules = sorted(
            (
                r.tag,
                tuple(i.text for i in r.iter("id")),
                tuple(sorted(t.text for t in r.findall("publish/topics/topic"))),
                tuple(sorted(t.text for t in r.findall("subscribe/topics/topic"))),
            )
            for r in grant
            if r.tag.endswith("_rule")
        )
        out[grant.get("name")] = (grant.findtext("subject_name"), grant.findtext("validity/not_before"), rules, grant.findtext("default"))
    return out


@pytest.mark.parametrize("ns", ["uav1", ""])
def test_sros2_reads_the_policy_and_writes_the_same_permissions(ns, tmp_path):
    # on a ROS machine: sros2's own schema check and transform, against this module's
    sros2_policy = pytest.importorskip("sros2.policy")
    from lxml import etree

    path = tmp_path / "policy.xml"
    path.write_text(policy_xml(GraphSpec(namespace=ns, record=str(tmp_path), foxglove=0)))
    tree = sros2_policy.load_policy(path)  # raises unless valid against sros2's policy.xsd
    xsl = etree.XSLT(etree.parse(str(sros2_policy.get_transport_template("dds", "permissions.xsl"))))
    xsd = etree.XMLSchema(etree.parse(str(sros2_policy.get_transport_schema("dds", "permissions.xsd"))))
    ours = read_policy(path)
    dates = ("2026-01-01T00:00:00", "2036-01-01T00:00:00")
    for enclave in tree.getroot().find("enclaves"):
        policy = etree.Element("policy")
        etree.SubElement(policy, "enclaves").append(enclave.__copy__())
        params = {"not_valid_before": etree.XSLT.strparam(dates[0]), "not_valid_after": etree.XSLT.strparam(dates[1])}
        theirs = xsl(policy, allow_ros_discovery_topic=etree.XSLT.strparam("1"), **params)
        for domain in theirs.findall("permissions/grant/*/domains/id"):
            domain.text = "7"
        xsd.assertValid(theirs)
        mine = ET.fromstring(permissions_xml(ours, enclave.get("path"), 7, dates))
        xsd.assertValid(etree.fromstring(ET.tostring(mine)))
        assert _rules(mine) == _rules(ET.fromstring(etree.tostring(theirs))), enclave.get("path")
