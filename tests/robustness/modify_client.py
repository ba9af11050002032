"""A person's client in a process of its own: a zenoh client session on the agent's router that sends the
modifier's ``modify`` requests it is told to, at the moment it is told to.

Run as ``python modify_client.py AGENT PORT``; reads lines ``go <unix time> <predicate>`` from stdin,
sleeps until that time, sends the request, and prints one JSON line: the outcome's ``version``,
``replaced`` (the version the change was made against), ``decision``, and when the request was sent and
answered (``t0``, ``t1``, unix time) -- or ``error``. ``quit`` (or the end of stdin) ends it.
"""

import json
import sys
import time

from minidiarc.agent.bus import Bus, client_config
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import MinidiarcError


def main(agent: str, port: int) -> None:
    bus = Bus(agent, client_config(port))
    try:
        bus.wait_alive("modifier", timeout=10)
        print(json.dumps({"ready": True}), flush=True)
        for line in sys.stdin:
            if line.strip() in ("", "quit"):
                break
            _, at, predicate = line.split(" ", 2)
            time.sleep(max(float(at) - time.time(), 0))
            t0 = time.time()
            try:
                body = bus.request(rpc_key("modifier"), "modify", {"predicate": predicate.strip()}, timeout=30,
                                   require_alive="modifier").body
                out = {k: body.get(k) for k in ("version", "replaced", "decision", "name")}
            except MinidiarcError as e:
                out = {"error": f"{type(e).__name__}: {e}"}
            out.update(t0=t0, t1=time.time())
            print(json.dumps(out), flush=True)
    finally:
        bus.close()


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
