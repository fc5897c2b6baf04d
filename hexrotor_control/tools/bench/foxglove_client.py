"""A plain Foxglove WebSocket client: what the live-Foxglove tests and the benchmark watch a flight with.

The protocol's JSON control messages (``serverInfo``, ``advertise``, ``subscribe``) and its
binary frames (opcode 1: subscription id, log time, payload; opcode 2: server time), over
the ``websockets`` package (a dev requirement). Nothing here imports ROS.
"""

from __future__ import annotations

import argparse
import collections
import json
import struct
import sys
import time

#: The subprotocol foxglove-sdk 0.30 serves the Foxglove WebSocket protocol under (``foxglove.websocket.v1`` before).
SUBPROTOCOL = "foxglove.sdk.v1"


class FoxgloveClient:
    """One connection: advertised channels by topic, and every message received on a subscription.

    Parameters
    ----------
    url : str
        ``ws://host:port``.
    keep_payloads : bool
        Keep each message's bytes (tests decode them); off, only topic, log time and arrival time.
    """

    def __init__(self, url: str, keep_payloads: bool = True, open_timeout: float = 10.0) -> None:
        from websockets.sync.client import connect

        self.ws = connect(url, subprotocols=[SUBPROTOCOL], open_timeout=open_timeout)
        self.keep_payloads = keep_payloads
        self.channels: dict[str, dict] = {}  # topic -> advertised channel (id, encoding, schemaName, schema, ...)
        self.subscribed: dict[int, str] = {}  # subscription id -> topic
        self.messages: list[tuple[str, int, bytes, float]] = []  # (topic, log time ns, payload, monotonic arrival s)
        self.time_ns: int | None = None
        self.closed = False

    def poll(self, timeout: float = 0.01) -> None:
        """Take one frame if one comes within ``timeout`` s."""
        from websockets.exceptions import ConnectionClosed

        if self.closed:
            return
        try:
            frame = self.ws.recv(timeout=timeout)
        except TimeoutError:
            return
        except ConnectionClosed:  # the server stopped (the flight is over)
            self.closed = True
            return
        if isinstance(frame, str):
            msg = json.loads(frame)
            if msg.get("op") == "advertise":
                self.channels.update({c["topic"]: c for c in msg["channels"]})
        elif frame[0] == 1:
            sub, log_time = struct.unpack_from("<IQ", frame, 1)
            self.messages.append((self.subscribed.get(sub, "?"), log_time, bytes(frame[13:]) if self.keep_payloads else b"", time.monotonic()))
        elif frame[0] == 2:
            self.time_ns = struct.unpack_from("<Q", frame, 1)[0]

    def subscribe(self, topic: str) -> None:
        """Subscribe to an advertised topic (again: a new subscription)."""
        sid = len(self.subscribed) + 1
        self.subscribed[sid] = topic
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": sid, "channelId": self.channels[topic]["id"]}]}))

    def watch_all(self, until: float) -> None:
        """Subscribe to every channel as it is advertised, take messages until ``until`` (monotonic s) or the server closes."""
        asked: dict[str, float] = {}
        while not self.closed and time.monotonic() < until:
            self.poll(0.05)
            now = time.monotonic()
            heard = {m[0] for m in self.messages}
            for topic in self.channels:
                # a channel just advertised can refuse a subscription (foxglove-sdk 0.30: "unknown channel"): asked again
                if topic not in heard and now - asked.get(topic, -1e9) > 1.0:
                    self.subscribe(topic)
                    asked[topic] = now

    def close(self) -> None:
        """Close the connection."""
        self.ws.close()


def connect_when_up(url: str, timeout: float = 120.0, keep_payloads: bool = False) -> FoxgloveClient:
    """A client of ``url`` once a server answers there (tried again until ``timeout`` s)."""
    end = time.monotonic() + timeout
    while True:
        try:
            return FoxgloveClient(url, keep_payloads=keep_payloads, open_timeout=2.0)
        except OSError:
            if time.monotonic() > end:
                raise
            time.sleep(0.2)


def main(argv: list[str] | None = None) -> int:
    """``python -m hexrotor_control.tools.bench.foxglove_client URL``: watch every channel until the server stops; print the counts (JSON)."""
    ap = argparse.ArgumentParser(prog="python -m hexrotor_control.tools.bench.foxglove_client", description=main.__doc__)
    ap.add_argument("url")
    ap.add_argument("--timeout", type=float, default=1800.0, help="give up after this many seconds")
    a = ap.parse_args(argv)
    end = time.monotonic() + a.timeout
    client = connect_when_up(a.url, a.timeout)
    client.watch_all(end)
    client.close()
    print(json.dumps({"messages": len(client.messages), "by_topic": collections.Counter(m[0] for m in client.messages)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
