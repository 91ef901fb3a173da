"""lgc-dsky: the browser DSKY's server. Serves the page (tools/lgc-dsky/web) and bridges the
bench's bus to it over a WebSocket: LEM_DSKY_DISPLAY to the page, the page's key presses to
LEM_DSKY_KEYS. See docs/lgc-dsky.md, "The browser DSKY".

  lgc-dsky [--url udpm://239.255.76.67:7667?ttl=0] [--bind 127.0.0.1] [--port 8017]
  lgc-dsky --log RUN/run.lcmlog [--speed X] [--from S]     read-only replay
"""
import argparse
import asyncio
import http
import json
import os
import signal
import sys

from websockets.asyncio.server import serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Response

import display
import keys
import sources

WEB = os.path.join(os.path.dirname(os.path.abspath(__file__)), "web")
PAGES = {"/": ("index.html", "text/html"), "/index.html": ("index.html", "text/html"),
         "/dsky.css": ("dsky.css", "text/css"), "/dsky.js": ("dsky.js", "text/javascript"),
         "/decode.js": ("decode.js", "text/javascript")}


class Counters:
    """What was refused or dropped, by kind; each with its last reason (on the page and /status)."""

    def __init__(self):
        self.n = {}
        self.last = {}

    def count(self, kind, reason):
        self.n[kind] = self.n.get(kind, 0) + 1
        self.last[kind] = reason
        if self.n[kind] <= 5 or self.n[kind] % 100 == 0:
            print(f"lgc-dsky: refused ({kind}, {self.n[kind]}): {reason}", file=sys.stderr)


class Server:
    def __init__(self, args):
        self.args = args
        self.counters = Counters()
        self.clients = set()
        self.last_display = None
        self.displays = 0
        self.keys_sent = 0
        if args.log:
            self.source = sources.Replay(args.log, self.on_display, self.counters, args.speed, args.start_s)
        else:
            self.source = sources.Live(args.url, self.on_display, self.counters)

    def status(self):
        s = dict(self.source.describe())
        s.update(type="status", displays=self.displays, keys_sent=self.keys_sent, refused=dict(self.counters.n),
                 last_refusal=dict(self.counters.last), clients=len(self.clients))
        return s

    def on_display(self, msg):
        if msg is None:  # the replay ended
            self.broadcast(json.dumps(self.status()))
            return
        self.displays += 1
        self.last_display = json.dumps(display.to_json(msg))
        self.broadcast(self.last_display)

    def broadcast(self, text):
        for ws in list(self.clients):
            asyncio.ensure_future(self._send(ws, text))

    async def _send(self, ws, text):
        try:
            await ws.send(text)
        except ConnectionClosed:
            self.clients.discard(ws)

    def allowed_origins(self):
        port = self.args.port_bound
        hosts = {self.args.bind, "localhost", "127.0.0.1", "[::1]"}
        return {f"http://{h}:{port}" for h in hosts}

    def http(self, connection, request):
        path = request.path.split("?", 1)[0]
        origin = request.headers.get("Origin")
        if path == "/ws":
            # Another site open in the same browser may not press keys on this one.
            if origin is not None and origin not in self.allowed_origins():
                self.counters.count("origin", f"WebSocket from origin {origin}")
                return connection.respond(http.HTTPStatus.FORBIDDEN, f"origin {origin} refused\n")
            return None
        if path == "/status":
            return self._response(200, "application/json", json.dumps(self.status()).encode())
        page = PAGES.get(path)
        if page is None:
            return connection.respond(http.HTTPStatus.NOT_FOUND, f"no page {path}\n")
        with open(os.path.join(WEB, page[0]), "rb") as f:
            return self._response(200, page[1] + "; charset=utf-8", f.read())

    @staticmethod
    def _response(code, ctype, body):
        h = Headers([("Content-Type", ctype), ("Content-Length", str(len(body))), ("Cache-Control", "no-store")])
        return Response(code, http.HTTPStatus(code).phrase, h, body)

    async def handler(self, ws):
        self.clients.add(ws)
        if hasattr(self.source, "on_client"):
            self.source.on_client()
        try:
            await ws.send(json.dumps(self.status()))
            if self.last_display:
                await ws.send(self.last_display)
            async for frame in ws:
                await self.on_frame(ws, frame)
        except ConnectionClosed:
            pass
        finally:
            self.clients.discard(ws)
            if getattr(self.source, "pro", False):  # a page that goes away lets go of PRO
                self.source.send("pro", False)

    async def on_frame(self, ws, frame):
        try:
            action, value = keys.parse(frame)
            seq = self.source.send(action, value)
        except keys.Refused as e:
            self.counters.count(e.kind, str(e))
            await ws.send(json.dumps({"type": "refused", "kind": e.kind, "reason": str(e)}))
            await ws.send(json.dumps(self.status()))
            return
        self.keys_sent += 1
        await ws.send(json.dumps({"type": "sent", "seq": seq, "action": action, "value": value}))

    async def main(self):
        loop = asyncio.get_running_loop()
        stop = loop.create_future()
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(sig, stop.set_result, None)
        async with serve(self.handler, self.args.bind, self.args.port, process_request=self.http,
                         max_size=keys.MAX_FRAME_BYTES * 4) as srv:
            self.args.port_bound = srv.sockets[0].getsockname()[1]
            self.source.attach(loop)
            print(f"lgc-dsky: http://{self.args.bind}:{self.args.port_bound}/  ({self.source.describe()['mode']}: "
                  f"{self.source.describe()['source']})", flush=True)
            if self.args.port_file:
                with open(self.args.port_file + ".tmp", "w") as f:
                    f.write(f"{self.args.port_bound}\n")
                os.replace(self.args.port_file + ".tmp", self.args.port_file)
            await stop
        print(f"lgc-dsky: {self.displays} displays shown, {self.keys_sent} key messages sent, refused "
              f"{dict(self.counters.n) or 'nothing'}", file=sys.stderr)


def main(argv=None):
    p = argparse.ArgumentParser(prog="lgc-dsky", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--url", default="udpm://239.255.76.67:7667?ttl=0",
                   help="the live run's bus (the bench's bus.udpm_url); default the bench's udpm")
    p.add_argument("--log", help="replay this run.lcmlog instead (read-only: keys are refused)")
    p.add_argument("--speed", type=float, default=1.0, help="replay speed, times sim time (default 1)")
    p.add_argument("--from", dest="start_s", type=float, default=0.0, help="replay from this sim time [s]")
    p.add_argument("--bind", default="127.0.0.1",
                   help="address to serve on (default 127.0.0.1: this machine only; anything else lets others key the LGC)")
    p.add_argument("--port", type=int, default=8017, help="HTTP and WebSocket port (0: any free one)")
    p.add_argument("--port-file", help="write the port served on to this file once listening (tests)")
    args = p.parse_args(argv)
    if args.speed <= 0:
        p.error(f"--speed {args.speed}: must be positive")
    if args.log and not os.path.isfile(args.log):
        p.error(f"--log {args.log}: no such file")
    if not args.url.startswith("udpm://") and not args.log:
        p.error(f"--url {args.url}: a live run's bus is udpm:// (memq runs live inside one process)")
    if args.bind not in ("127.0.0.1", "localhost", "::1"):
        print(f"lgc-dsky: serving on {args.bind}: anyone who reaches it can key the computer", file=sys.stderr)
    try:
        server = Server(args)
    except (IOError, OSError, RuntimeError) as e:
        print(f"lgc-dsky: {args.log or args.url}: {e}", file=sys.stderr)
        return 1
    try:
        asyncio.run(server.main())
    except OSError as e:
        print(f"lgc-dsky: cannot serve on {args.bind}:{args.port}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
