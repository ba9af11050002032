"""The web console's HTTP side: one page and the JSON API behind it (aiohttp).

:class:`WebServer` serves a :class:`~.console.Console` on an asyncio loop of its own thread, so the
command line (and a test) starts it, goes on, and stops it. Every bus request runs on a small thread
pool, never on the loop; what the console hears from the bus reaches browsers as server-sent events
(``GET /api/events``).

Safe by default:

- it binds 127.0.0.1 unless told otherwise; bound anywhere else it asks every request for the token
  printed at start-up (header ``X-Minidiarc-Token``, ``Authorization: Bearer``, or the cookie the page
  gets by opening ``/?token=...``); bound to loopback it refuses a ``Host`` header that is not its own
  (a web page elsewhere cannot reach it by renaming itself);
- the speaker's role, as the goal manager knows it, decides what the API accepts: undo and "use the old
  version" from a user are refused with 403 before anything is sent, and so is a modification said by one;
- a body over 64 KiB, malformed JSON, a missing field, an unknown route get a 4xx with a reason in JSON
  (``{"error": ...}``); any other failure is a 5xx with a sentence, never a traceback, and the server
  keeps serving.

The routes are listed in :data:`ROUTES`; README documents them.
"""

from __future__ import annotations

import asyncio
import hmac
import ipaddress
import json
import logging
import re
import secrets
import threading
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from typing import Any, Awaitable, Callable

from aiohttp import web

from minidiarc.agent.errors import BusError, BusTimeoutError, MinidiarcError, NotFoundError, RemoteError

from .console import Console

log = logging.getLogger(__name__)

MAX_BODY = 64 * 1024
MAX_TEXT = 2000
TOKEN_HEADER = "X-Minidiarc-Token"
TOKEN_COOKIE = "minidiarc_token"
STATIC = {"console.css": "text/css", "console.js": "text/javascript", "index.html": "text/html"}
"""The files the page is made of (package data of this package), and their types."""

SPEAKER_RE = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,39}\Z")
SCRIPT_RE = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,79}\Z")
LOOPBACK_NAMES = ("localhost",)


class Refused(Exception):
    """A request the API does not accept: ``status`` and a reason for the person or program that sent it."""

    def __init__(self, status: int, reason: str, **extra: Any):
        super().__init__(reason)
        self.status, self.reason, self.extra = status, reason, extra


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def _json_error(status: int, reason: str, **extra: Any) -> web.Response:
    return web.json_response({"error": reason, **extra}, status=status)


# --- request checks ------------------------------------------------------------------------------

async def read_json(request: web.Request) -> dict:
    if request.content_length is not None and request.content_length > MAX_BODY:
        raise Refused(413, f"the body is {request.content_length} bytes; at most {MAX_BODY} are accepted")
    if request.content_type != "application/json":
        raise Refused(415, f"send the body as application/json, not {request.content_type or 'nothing'}")
    try:
        raw = await request.read()
    except web.HTTPRequestEntityTooLarge:
        raise Refused(413, f"the body is larger than {MAX_BODY} bytes") from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise Refused(400, "the body is not UTF-8 text") from None
    except json.JSONDecodeError as e:
        raise Refused(400, f"the body is not JSON: {e.msg} at line {e.lineno}, column {e.colno}") from None
    if not isinstance(data, dict):
        raise Refused(400, f"the body must be a JSON object, not {type(data).__name__}")
    return data


def text_field(data: dict, key: str, limit: int = MAX_TEXT) -> str:
    value = data.get(key)
    if not isinstance(value, str) or not value.strip():
        raise Refused(400, f"the field {key!r} must be a non-empty string")
    if len(value) > limit:
        raise Refused(400, f"the field {key!r} is {len(value)} characters long; at most {limit} are accepted")
    return value.strip()


def speaker_of(value: Any) -> str:
    if not isinstance(value, str) or not SPEAKER_RE.match(value):
        raise Refused(400, "the speaker must be a name of letters, digits and _ (starting with a letter, "
                           f"at most 40), not {value!r}")
    return value.lower()


def script_name(value: str) -> str:
    if not SCRIPT_RE.match(value):
        raise Refused(404, f"there is no script called {value!r}: script names are letters, digits and _")
    return value


# --- the server ------------------------------------------------------------------------------------

class WebServer:
    """Serves ``console`` on ``host:port`` (port 0: any free one) from :meth:`start` until :meth:`stop`.
    ``token``: required from every request when given; by default one is made when ``host`` is not
    loopback."""

    def __init__(self, console: Console, host: str = "127.0.0.1", port: int = 8765, token: str | None = None,
                 speaker: str = "brad", title: str = ""):
        self.console = console
        self.host, self.port = host, port
        self.token = token if token is not None else (None if is_loopback(host) else secrets.token_urlsafe(24))
        self.speaker = speaker
        self.title = title or f"minidiarc — {console.bus.agent}"
        self._pool = ThreadPoolExecutor(max_workers=8, thread_name_prefix="web-bus")
        self._talk = ThreadPoolExecutor(max_workers=8, thread_name_prefix="web-talk")
        """Saying and restoring wait for a goal to finish: their own threads, so looking never waits."""
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stopping: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self.app = self._build()

    # --- lifecycle ----------------------------------------------------------------------------

    @property
    def url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}/"

    @property
    def login_url(self) -> str:
        """The address to open in a browser (with the token when one is needed)."""
        return self.url + (f"?token={self.token}" if self.token else "")

    def start(self, timeout: float = 20.0) -> "WebServer":
        ready: dict = {}
        done = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(ready, done), name="web-server", daemon=True)
        self._thread.start()
        if not done.wait(timeout):
            raise BusTimeoutError(f"the web console did not start within {timeout:g} s")
        if "error" in ready:
            self._pool.shutdown(wait=False)
            self._talk.shutdown(wait=False)
            raise ready["error"]
        return self

    def _run(self, ready: dict, done: threading.Event) -> None:
        loop = self._loop = asyncio.new_event_loop()
        asyncio.set_event_loop(loop)
        self._stopping = asyncio.Event()
        runner = web.AppRunner(self.app, access_log=None, handle_signals=False, shutdown_timeout=2.0)
        try:
            loop.run_until_complete(runner.setup())
            site = web.TCPSite(runner, self.host, self.port, reuse_address=True)
            try:
                loop.run_until_complete(site.start())
            except OSError as e:
                raise MinidiarcError(f"cannot listen on {self.host}:{self.port}: {e.strerror or e}") from None
            if self.port == 0:
                self.port = runner.addresses[0][1]
        except BaseException as e:
            ready["error"] = e
            loop.run_until_complete(runner.cleanup())
            loop.close()
            done.set()
            return
        done.set()
        try:
            loop.run_until_complete(self._stopping.wait())
        finally:
            loop.run_until_complete(runner.cleanup())
            left = asyncio.all_tasks(loop)
            for task in left:
                task.cancel()
            loop.run_until_complete(asyncio.gather(*left, return_exceptions=True))
            loop.close()

    def stop(self) -> None:
        if self._loop is not None and self._stopping is not None and not self._loop.is_closed():
            self._loop.call_soon_threadsafe(self._stopping.set)
        if self._thread is not None:
            self._thread.join(10.0)
            self._thread = None
        self._pool.shutdown(wait=False, cancel_futures=True)
        self._talk.shutdown(wait=False, cancel_futures=True)

    def __enter__(self) -> "WebServer":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    # --- the app ------------------------------------------------------------------------------

    def _build(self) -> web.Application:
        app = web.Application(client_max_size=MAX_BODY, middlewares=[self._errors, self._guard])
        for method, path, handler in self.routes():
            app.router.add_route(method, path, handler)
        app.on_shutdown.append(self._on_shutdown)
        return app

    def routes(self) -> list[tuple[str, str, Callable[[web.Request], Awaitable[web.StreamResponse]]]]:
        return [
            ("GET", "/", self.page), ("GET", "/static/{file}", self.static),
            ("GET", "/api/info", self.info), ("GET", "/api/role", self.role),
            ("POST", "/api/say", self.say), ("POST", "/api/stop", self.stop_goal),
            ("POST", "/api/reset", self.reset_scene),
            ("POST", "/api/undo", self.undo), ("POST", "/api/use-old", self.use_old),
            ("GET", "/api/scripts", self.scripts), ("GET", "/api/scripts/{name}", self.script),
            ("GET", "/api/history/{name}", self.history), ("GET", "/api/beliefs", self.beliefs),
            ("GET", "/api/goals", self.goals), ("GET", "/api/picture.png", self.picture_png),
            ("GET", "/api/picture", self.picture_info), ("GET", "/api/events", self.events),
        ]

    async def _on_shutdown(self, app) -> None:
        if self._stopping is not None:
            self._stopping.set()

    async def _bus(self, fn: Callable, *args) -> Any:
        return await asyncio.get_running_loop().run_in_executor(self._pool, fn, *args)

    async def _wait_for_goal(self, fn: Callable, *args) -> Any:
        return await asyncio.get_running_loop().run_in_executor(self._talk, fn, *args)

    # --- middlewares --------------------------------------------------------------------------

    @web.middleware
    async def _errors(self, request: web.Request, handler) -> web.StreamResponse:
        try:
            return await handler(request)
        except Refused as e:
            return _json_error(e.status, e.reason, **e.extra)
        except web.HTTPRequestEntityTooLarge:
            return _json_error(413, f"the body is larger than {MAX_BODY} bytes")
        except web.HTTPException as e:
            if e.status < 400:
                raise
            reason = {404: f"no such page or API route: {request.method} {request.path}",
                      405: f"{request.path} does not accept {request.method}"}.get(e.status, e.reason)
            return _json_error(e.status, reason)
        except NotFoundError as e:
            return _json_error(404, str(e))
        except (BusTimeoutError, BusError) as e:
            if isinstance(e, RemoteError) and e.kind in ("MessageError", "NotFoundError"):
                return _json_error(404 if e.kind == "NotFoundError" else 400, e.message)
            log.warning("web console: %s %s: %s", request.method, request.path, e)
            return _json_error(503, f"the robot did not answer: {e}")
        except MinidiarcError as e:
            return _json_error(400, str(e))
        except (asyncio.CancelledError, ConnectionResetError):
            raise
        except Exception:
            log.exception("web console: %s %s failed", request.method, request.path)
            return _json_error(500, "something went wrong inside the web console; it keeps serving")

    @web.middleware
    async def _guard(self, request: web.Request, handler) -> web.StreamResponse:
        if is_loopback(self.host):
            name = (request.host or "").rsplit(":", 1)[0] if not (request.host or "").endswith("]") \
                else request.host
            if not is_loopback(name.strip("[]")):
                raise Refused(421, f"this console answers only to its own address ({self.url}), "
                                   f"not to {request.host!r}")
        if self.token is None:
            return await handler(request)
        given = request.query.get("token") if request.path == "/" else None
        if given is not None and hmac.compare_digest(given, self.token):
            response = web.HTTPFound("/")
            response.set_cookie(TOKEN_COOKIE, self.token, httponly=True, samesite="Strict")
            raise response
        sent = (request.headers.get(TOKEN_HEADER) or request.cookies.get(TOKEN_COOKIE)
                or _bearer(request.headers.get("Authorization", "")))
        if sent is None or not hmac.compare_digest(sent, self.token):
            if request.path == "/":
                return web.Response(status=401, content_type="text/html", text=NEEDS_TOKEN)
            raise Refused(401, "this console needs its token: open the address printed when it started, or "
                               f"send the token as the {TOKEN_HEADER} header")
        return await handler(request)

    # --- the page ------------------------------------------------------------------------------

    async def page(self, request: web.Request) -> web.Response:
        return web.Response(text=_static_text("index.html"), content_type="text/html",
                            headers={"Cache-Control": "no-store", **SECURITY_HEADERS})

    async def static(self, request: web.Request) -> web.Response:
        name = request.match_info["file"]
        if name not in STATIC or name == "index.html":
            raise Refused(404, f"no such file: {name!r}")
        return web.Response(text=_static_text(name), content_type=STATIC[name],
                            headers={"Cache-Control": "no-cache"})

    async def info(self, request: web.Request) -> web.Response:
        return web.json_response({"agent": self.console.bus.agent, "title": self.title, "speaker": self.speaker,
                                  "token_required": self.token is not None})

    # --- talking ------------------------------------------------------------------------------

    async def role(self, request: web.Request) -> web.Response:
        speaker = speaker_of(request.query.get("speaker", self.speaker))
        return web.json_response(await self._bus(self.console.role, speaker))

    async def say(self, request: web.Request) -> web.Response:
        data = await read_json(request)
        speaker = speaker_of(data.get("speaker", self.speaker))
        text = text_field(data, "text")
        out = await self._wait_for_goal(self.console.say, speaker, text)
        forbidden = bool(out.pop("forbidden", False))
        return web.json_response(out, status=403 if forbidden else 200)

    async def stop_goal(self, request: web.Request) -> web.Response:
        await read_json(request)
        return web.json_response({"cancelled": await self._bus(self.console.stop)})

    async def reset_scene(self, request: web.Request) -> web.Response:
        await read_json(request)
        return web.json_response(await self._wait_for_goal(self.console.reset))

    async def undo(self, request: web.Request) -> web.Response:
        return await self._restore(request, "undo")

    async def use_old(self, request: web.Request) -> web.Response:
        return await self._restore(request, "use-old")

    async def _restore(self, request: web.Request, how: str) -> web.Response:
        data = await read_json(request)
        speaker = speaker_of(data.get("speaker", self.speaker))
        name = script_name(text_field(data, "name", 80))
        role = await self._bus(self.console.role, speaker)
        if not role.get("may_change"):
            raise Refused(403, f"only a supervisor may change skills; {speaker} is a {role.get('role', 'user')}",
                          role=role.get("role"))
        return web.json_response(await self._wait_for_goal(self.console.restore, speaker, name, how))

    # --- looking ------------------------------------------------------------------------------

    async def scripts(self, request: web.Request) -> web.Response:
        return web.json_response({"scripts": await self._bus(self.console.scripts)})

    async def script(self, request: web.Request) -> web.Response:
        name = script_name(request.match_info["name"])
        version = request.query.get("version")
        if version is not None and not (version.isdigit() and 0 < int(version) < 10**9):
            raise Refused(400, f"version must be a whole number from 1, not {version!r}")
        return web.json_response(await self._bus(self.console.script, name, int(version) if version else None))

    async def history(self, request: web.Request) -> web.Response:
        name = script_name(request.match_info["name"])
        return web.json_response(await self._bus(self.console.history, name))

    async def beliefs(self, request: web.Request) -> web.Response:
        return web.json_response({"facts": await self._bus(self.console.beliefs)})

    async def goals(self, request: web.Request) -> web.Response:
        return web.json_response({"goals": self.console.goals()})

    async def picture_png(self, request: web.Request) -> web.Response:
        shot = await self._bus(self.console.picture)
        if shot is None:
            raise Refused(503, "there is no picture yet: the robot's body did not answer")
        return web.Response(body=shot["png"], content_type="image/png",
                            headers={"Cache-Control": "no-store", "X-Picture-Seq": str(shot["seq"])})

    async def picture_info(self, request: web.Request) -> web.Response:
        shot = await self._bus(self.console.picture)
        if shot is None:
            raise Refused(503, "there is no picture yet: the robot's body did not answer")
        return web.json_response({k: shot[k] for k in ("seq", "labels", "width", "height")})

    async def events(self, request: web.Request) -> web.StreamResponse:
        response = web.StreamResponse(headers={"Content-Type": "text/event-stream", "Cache-Control": "no-store",
                                               "X-Accel-Buffering": "no"})
        await response.prepare(request)
        loop = asyncio.get_running_loop()
        queue: asyncio.Queue = asyncio.Queue(maxsize=1000)

        def push(event: dict) -> None:
            loop.call_soon_threadsafe(_offer, queue, event)
        forget = self.console.listen(push)
        stopping = asyncio.ensure_future(self._stopping.wait())    # the server stops: end the stream now
        try:
            await response.write(b"retry: 1000\n\n")
            while True:
                next_event = asyncio.ensure_future(queue.get())
                done, _ = await asyncio.wait({next_event, stopping}, timeout=10.0,
                                             return_when=asyncio.FIRST_COMPLETED)
                if next_event not in done:
                    next_event.cancel()
                    if stopping in done:
                        break
                    await response.write(b": still here\n\n")
                    continue
                event = next_event.result()
                data = json.dumps(event, separators=(",", ":"))
                await response.write(f"event: {event['type']}\ndata: {data}\n\n".encode())
        except (ConnectionResetError, asyncio.CancelledError):
            pass
        finally:
            stopping.cancel()
            forget()
        return response


def _offer(queue: asyncio.Queue, event: dict) -> None:
    if queue.full():  # a browser that stopped reading loses the oldest events, not the server
        queue.get_nowait()
    queue.put_nowait(event)


def _bearer(value: str) -> str | None:
    return value[7:].strip() if value.lower().startswith("bearer ") else None


def _static_text(name: str) -> str:
    return resources.files(__package__).joinpath("static", name).read_text(encoding="utf-8")


SECURITY_HEADERS = {"Content-Security-Policy": "default-src 'self'; img-src 'self' data:; object-src 'none'; "
                                               "base-uri 'none'; frame-ancestors 'none'",
                    "X-Content-Type-Options": "nosniff", "Referrer-Policy": "no-referrer"}

NEEDS_TOKEN = """<!doctype html><meta charset="utf-8"><title>minidiarc: token needed</title>
<body style="font-family: sans-serif; margin: 3em">
<h1>This console needs its token</h1>
<p>Open the address that <code>minidiarc web</code> printed when it started (it ends in
<code>?token=...</code>).</p></body>
"""
