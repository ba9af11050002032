"""Config builders: loopback only, multicast off, explicit endpoints (checked in the config's JSON)."""

from __future__ import annotations

import logging
import os
import socket

import pytest

from minidiarc.agent.bus import (
    LINK_PROTOCOLS, PORT_RANGE_ENV, check_loopback_endpoint, client_config, config_from_file, config_json, free_port,
    loopback_config, router_config)
from minidiarc.agent.errors import BusConfigError

NOT_LOOPBACK = [
    "tcp/0.0.0.0:7447", "tcp/[::]:0", "tcp/[::]:7447", "tcp/192.168.1.20:7447", "tcp/127.0.0.2:7447",
    "tcp/example.com:7447", "udp/127.0.0.1:7447", "quic/127.0.0.1:7447", "tcp/127.0.0.1:7447#iface=eth0",
    "tcp/127.0.0.1", "tcp/127.0.0.1:99999", "unixsock-stream/relative.sock", "", "127.0.0.1:7447",
]


@pytest.mark.parametrize("endpoint", NOT_LOOPBACK)
@pytest.mark.parametrize("where", ["listen", "connect"])
def test_non_loopback_endpoints_are_refused(endpoint, where):
    with pytest.raises(BusConfigError, match="not loopback|out of range"):
        loopback_config("peer", **{where: [endpoint]})


@pytest.mark.parametrize("endpoint", ["tcp/127.0.0.1:7447", "tcp/localhost:1", "unixsock-stream//tmp/x.sock"])
def test_loopback_endpoints_are_accepted(endpoint):
    assert check_loopback_endpoint(endpoint) == endpoint


def test_a_single_string_is_not_taken_for_a_list():
    with pytest.raises(BusConfigError, match="list of endpoints"):
        loopback_config("peer", listen="tcp/127.0.0.1:7447")


def _built(port):
    return {
        "peer": loopback_config(),
        "peer-listening": loopback_config("peer", listen=[f"tcp/127.0.0.1:{port}"]),
        "router": router_config(port),
        "client": client_config(port),
        "namespaced": loopback_config(namespace="robot1"),
    }


@pytest.mark.parametrize("which", ["peer", "peer-listening", "router", "client", "namespaced"])
def test_every_built_config_is_loopback_with_multicast_off(which):
    conf = config_json(_built(7447)[which])
    assert conf["scouting"]["multicast"]["enabled"] is False
    listen, connect = conf["listen"]["endpoints"], conf["connect"]["endpoints"]
    assert isinstance(listen, list) and isinstance(connect, list)  # explicit, not zenoh's per-mode defaults
    for endpoint in listen + connect:
        assert endpoint.startswith(("tcp/127.0.0.1:", "tcp/localhost:", "unixsock-stream//"))
    assert conf["transport"]["link"]["protocols"] == list(LINK_PROTOCOLS)


def test_the_default_peer_listens_nowhere():
    conf = config_json(loopback_config())
    assert conf["mode"] == "peer" and conf["listen"]["endpoints"] == [] and conf["connect"]["endpoints"] == []


def test_router_and_client_shapes():
    router, client = config_json(router_config(7000)), config_json(client_config(7000, wait=3))
    assert router["mode"] == "router" and router["listen"]["endpoints"] == ["tcp/127.0.0.1:7000"]
    assert router["scouting"]["delay"] == 0
    assert client["mode"] == "client" and client["connect"]["endpoints"] == ["tcp/127.0.0.1:7000"]
    assert client["connect"]["timeout_ms"] == 3000 and client["connect"]["retry"]["period_init_ms"] == 50
    assert client["listen"]["endpoints"] == []
    assert config_json(loopback_config(namespace="r2"))["namespace"] == "r2"


@pytest.mark.parametrize("kwargs, match", [
    ({"mode": "bridge"}, "mode must be"),
    ({"mode": "client"}, "needs a connect endpoint"),
    ({"mode": "client", "connect": ["tcp/127.0.0.1:1"], "listen": ["tcp/127.0.0.1:2"]}, "does not listen"),
])
def test_inconsistent_configs_are_refused(kwargs, match):
    with pytest.raises(BusConfigError, match=match):
        loopback_config(**kwargs)


def test_a_users_file_may_name_other_hosts_and_is_warned_about(tmp_path, caplog):
    path = tmp_path / "deploy.json5"
    path.write_text('{ mode: "peer", connect: { endpoints: ["tcp/10.1.2.3:7447"] } }')
    with caplog.at_level(logging.WARNING, logger="minidiarc.agent.bus"):
        conf = config_json(config_from_file(path))
    assert conf["connect"]["endpoints"] == ["tcp/10.1.2.3:7447"]
    assert "multicast scouting is enabled" in caplog.text and "all interfaces" in caplog.text


def test_a_client_file_without_listen_endpoints_is_not_said_to_listen(tmp_path, caplog):
    """README's ws.json5: a client opens no listener, so nothing listens on all interfaces."""
    path = tmp_path / "ws.json5"
    path.write_text('{ mode: "client", connect: { endpoints: ["tcp/127.0.0.1:7447"], timeout_ms: 20000 },\n'
                    '  scouting: { multicast: { enabled: false } } }')
    with caplog.at_level(logging.WARNING, logger="minidiarc.agent.bus"):
        config_from_file(path)
    assert caplog.text == ""
    path.write_text('{ mode: "client", connect: { endpoints: ["tcp/10.1.2.3:7447"] } }')
    with caplog.at_level(logging.WARNING, logger="minidiarc.agent.bus"):
        config_from_file(path)
    assert "multicast scouting is enabled" in caplog.text and "all interfaces" not in caplog.text


def test_a_loopback_file_is_not_warned_about(tmp_path, caplog):
    path = tmp_path / "local.json5"
    path.write_text('{ mode: "peer", listen: { endpoints: [] }, scouting: { multicast: { enabled: false } } }')
    with caplog.at_level(logging.WARNING, logger="minidiarc.agent.bus"):
        config_from_file(path)
    assert caplog.text == ""


def test_bad_config_files_are_named(tmp_path):
    with pytest.raises(BusConfigError, match="no such zenoh config file"):
        config_from_file(tmp_path / "missing.json5")
    bad = tmp_path / "bad.json5"
    bad.write_text('{ scouting: { multicat: {} } }')
    with pytest.raises(BusConfigError, match="bad.json5: not a valid zenoh config"):
        config_from_file(bad)


def test_free_port_is_bindable_on_loopback():
    port = free_port()
    assert 0 < port <= 65535
    with socket.socket() as s:
        s.bind(("127.0.0.1", port))


def four_free_ports_below_the_ephemeral_ones() -> int:
    """The first of four consecutive ports free now, from this worker's range (no one else's)."""
    low = int(os.environ.get(PORT_RANGE_ENV, "20000-").split("-")[0])
    for first in range(low, low + 400, 4):
        try:
            for port in range(first, first + 4):
                with socket.socket() as s:
                    s.bind(("127.0.0.1", port))
        except OSError:
            continue
        return first
    raise AssertionError(f"no four free ports from {low}")


def test_free_port_keeps_to_its_range_skips_taken_ports_and_never_hands_one_twice(monkeypatch):
    low = four_free_ports_below_the_ephemeral_ones()
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", low))
        monkeypatch.setenv(PORT_RANGE_ENV, f"{low}-{low + 3}")
        got = set()
        for _ in range(3):
            port = free_port()
            assert low < port <= low + 3      # the bound port is skipped
            got.add(port)
        assert len(got) == 3
        with pytest.raises(BusConfigError, match="no free port left"):
            free_port()


@pytest.mark.parametrize("span", ["", "x-3", "5-4", "0-10", "1-70000"])
def test_a_bad_port_range_is_named(monkeypatch, span):
    monkeypatch.setenv(PORT_RANGE_ENV, span or " ")
    with pytest.raises(BusConfigError, match=PORT_RANGE_ENV):
        free_port()
