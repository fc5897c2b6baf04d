"""The bringup's published-vs-recorded report: which topics differ, and by how much."""

from hexrotor_control.tools.bringup.report import mismatches, traffic, traffic_error

#: A made-up flight: the sim's, the controllers' and the recorder's stats files.
STATS = [
    {"node": "/sim_node", "published": {"/clock": 501, "odometry": 501}},
    {"node": "/attitude_node", "published": {"command/motor_speed": 500}},
    {"node": "/position_node", "published": {"command/attitude": 100, "command/thrust": 100}},
    {
        "node": "/recorder_node",
        "published": {"recorder/ready": 1},
        "recorded": {"/clock": 501, "odometry": 501, "command/motor_speed": 499, "command/attitude": 100, "command/thrust": 100, "/tf": 501},
        "written": {"/clock": 501, "odometry": 500, "command/motor_speed": 499, "command/attitude": 100, "command/thrust": 100, "/tf": 501},
        "bag": "/tmp/bag",
    },
]


def test_each_topic_that_differs_is_named_with_its_counts():
    pub = {"odometry": 501, "command/motor_speed": 500, "/clock": 501}
    rec = {"odometry": 501, "command/motor_speed": 499, "/clock": 501, "/tf": 501}
    wrote = {"odometry": 500, "command/motor_speed": 499, "/clock": 501, "/tf": 501}
    assert mismatches(pub, rec, wrote) == [
        "command/motor_speed: published 500, received by the recorder 499, written to the bag 499",
        "odometry: published 501, received by the recorder 501, written to the bag 500",
    ]
    # a recorder's stats without the bag's own counts: what is known, nothing made up
    assert mismatches(pub, rec) == ["command/motor_speed: published 500, received by the recorder 499"]
    assert mismatches(pub, pub, pub) == []


def test_the_bringups_error_lists_every_differing_topic():
    _, same, bag = traffic(STATS)
    assert not same and bag == "/tmp/bag"
    assert traffic_error(STATS).splitlines() == [
        "error: the bag does not hold every published message:",
        "  command/motor_speed: published 500, received by the recorder 499, written to the bag 499",
        "  odometry: published 501, received by the recorder 501, written to the bag 500",
        "  recorder/ready: published 1, received by the recorder 0, written to the bag 0",
    ]
