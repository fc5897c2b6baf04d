"""hexrotor-bag: ``info BAG`` (a ROS-free ``ros2 bag info``) and ``recover BAG`` (:func:`hexrotor_control.graph.bag_read.recover`)."""

from __future__ import annotations

import sys

from hexrotor_control.graph.bag import BagError
from hexrotor_control.graph.bag_read import read_metadata, recover
from hexrotor_control.graph.provenance import describe, read_origin


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-bag``: ``info BAG`` (as ros2 bag info) or ``recover BAG``."""
    import argparse

    ap = argparse.ArgumentParser(prog="hexrotor-bag", description="Inspect or recover a rosbag2 MCAP bag without ROS.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("info", help="counts per topic from metadata.yaml, and what made the bag (MCAP metadata and attachments)").add_argument("bag")
    sub.add_parser("recover", help="rebuild a complete bag from what a killed recorder left").add_argument("bag")
    a = ap.parse_args(argv)
    try:
        if a.cmd == "info":
            s = read_metadata(a.bag)
            print(f"bag:      {s.path}\nduration: {s.duration_ns / 1e9:.3f} s\nstart:    {s.start_ns} ns since epoch\nmessages: {sum(s.counts.values())}")
            for topic, n in sorted(s.counts.items()):
                print(f"  {topic:45s} {n}")
            for k, v in s.custom.items():
                print(f"  custom_data {k}: {v}")
            print(describe(read_origin(a.bag)))  # what made the bag: MCAP metadata records and attachments
        else:
            print(f"recovered bag: {recover(a.bag)}")
    except (BagError, OSError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
