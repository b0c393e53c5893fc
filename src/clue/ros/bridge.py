"""A rosbridge v2 server over a WebSocket: the protocol's JSON operations that clients
such as ``roslibpy`` use, served from Python callables instead of a ROS graph.

Operations (rosbridge_suite's ROSBRIDGE_PROTOCOL.md): ``advertise``, ``unadvertise``,
``publish`` (both ways), ``subscribe`` (with ``throttle_rate``), ``unsubscribe``,
``call_service`` answered by ``service_response``, and ROS 2 actions as rosbridge 2.x
speaks them: ``send_action_goal`` answered by ``action_feedback`` messages and one
``action_result`` (``status`` a ``action_msgs/GoalStatus`` value, ``result`` false for
a goal that was never run: rejected, or no such action), and ``cancel_action_goal``.
Anything else is answered with a ``status`` message, as rosbridge does. Messages are
JSON text (``compression`` "none"; ``uint8[]`` fields as base64, which the message
builders of :mod:`clue.ros.msgs` write).

Service and action handlers run one at a time, in order, on one worker thread (what
rosbridge does unless told to run goals in threads of their own), so a handler may own
state that is not thread-safe, such as a renderer's GL context. A goal's feedback and
everything a handler publishes reach each client before its result, in order.

Needs the ``websockets`` package (the ``ros`` extra).
"""

from __future__ import annotations

import contextlib
import itertools
import json
import logging
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from clue.ros import RosDataError

LOG = logging.getLogger("clue.ros.bridge")

# action_msgs/msg/GoalStatus
STATUS_UNKNOWN, STATUS_ACCEPTED, STATUS_EXECUTING = 0, 1, 2
STATUS_SUCCEEDED, STATUS_CANCELED, STATUS_ABORTED = 4, 5, 6
SEND_QUEUE = 64  # messages waiting for one client: about 13 frames of a served camera


class GoalRejected(Exception):
    """Raised by an action handler that does not accept its goal."""


class ServiceFailed(Exception):
    """Raised by a service handler: the call fails (``result`` false) with this text."""


@dataclass
class ActionGoal:
    """One goal a client sent: its arguments, a way to send feedback, its cancel flag."""

    id: str
    action: str
    args: dict[str, Any]
    _send_feedback: Callable[[dict[str, Any]], None]
    cancelled: threading.Event = field(default_factory=threading.Event)

    def feedback(self, values: dict[str, Any]) -> None:
        self._send_feedback(values)


ServiceHandler = Callable[[dict[str, Any]], dict[str, Any]]
ActionHandler = Callable[[ActionGoal], tuple[int, dict[str, Any]]]


class _Client:
    """One connection: its subscriptions, and a thread of its own that sends what is
    queued for it in order. The worker that renders a frame hands its messages over and
    goes on with the next one while the socket writes (which let go of the GIL); a
    queue of :data:`SEND_QUEUE` messages bounds what waits for a slow client, whose
    sender then holds the worker back."""

    def __init__(self, conn: Any) -> None:
        self.conn = conn
        self.subs: dict[str, dict[str, int]] = {}  # topic -> subscription id -> throttle ms
        self.last_sent: dict[str, float] = {}
        self.goals: dict[str, ActionGoal] = {}
        self.closed = False
        self._out: queue.Queue[str | None] = queue.Queue(SEND_QUEUE)
        self._sender = threading.Thread(target=self._send_all, name="rosbridge-send",
                                        daemon=True)
        self._sender.start()

    def send(self, text: str) -> None:
        while not self.closed:  # a full queue: wait, unless the connection goes
            try:
                self._out.put(text, timeout=0.5)
                return
            except queue.Full:
                continue

    def close(self) -> None:
        """Stop sending (what is still queued is dropped: the peer is gone)."""
        self.closed = True
        with contextlib.suppress(queue.Full):
            self._out.put_nowait(None)

    def _send_all(self) -> None:
        while (text := self._out.get()) is not None:
            if self.closed:
                return
            try:
                self.conn.send(text)
            except Exception:  # the peer went away; its handler thread cleans up
                self.closed = True
                return

    def wants(self, topic: str) -> bool:
        """Whether a message on ``topic`` goes out now (subscribed, not throttled)."""
        subs = self.subs.get(topic)
        if not subs:
            return False
        throttle = min(subs.values())
        if throttle > 0:
            now = time.monotonic()
            if now - self.last_sent.get(topic, -1e9) < throttle / 1000.0:
                return False
            self.last_sent[topic] = now
        return True


class BridgeServer:
    """Topics, services and actions served over rosbridge v2 JSON at ``ws://host:port``
    (``port`` 0: any free port; :attr:`port` says which once :meth:`start` returned)."""

    def __init__(self, host: str = "127.0.0.1", port: int = 9090) -> None:
        self.host, self.port = host, port
        self._types: dict[str, str] = {}
        self._latched: dict[str, str] = {}  # topic -> last message (JSON), for latched topics
        self._latch: set[str] = set()
        self._services: dict[str, tuple[str, ServiceHandler]] = {}
        self._actions: dict[str, tuple[str, ActionHandler]] = {}
        self._listeners: dict[str, list[Callable[[dict[str, Any]], None]]] = {}
        self._clients: list[_Client] = []
        self._clients_lock = threading.Lock()
        self._jobs: queue.Queue[Callable[[], None] | None] = queue.Queue()
        self._server: Any = None
        self._threads: list[threading.Thread] = []

    # ------------------------------------------------------------------ what is served
    def advertise(self, topic: str, msgtype: str, latch: bool = False) -> None:
        """A topic this server publishes; a latched one hands its last message to every
        new subscriber."""
        self._types[topic] = msgtype
        if latch:
            self._latch.add(topic)

    def service(self, name: str, srvtype: str, handler: ServiceHandler) -> None:
        self._services[name] = (srvtype, handler)

    def action(self, name: str, acttype: str, handler: ActionHandler) -> None:
        self._actions[name] = (acttype, handler)

    def listen(self, topic: str, callback: Callable[[dict[str, Any]], None]) -> None:
        """Hear what clients publish on ``topic``."""
        self._listeners.setdefault(topic, []).append(callback)

    def run_job(self, job: Callable[[], None]) -> None:
        """Run ``job`` on the handlers' worker thread, after what is queued."""
        self._jobs.put(job)

    def publish(self, topic: str, msg: dict[str, Any] | str) -> None:
        """Send ``msg`` to every client subscribed to ``topic``, encoded once; ``msg``
        may be the message's JSON text already (:func:`clue.ros.msgs.image_json`)."""
        body = msg if isinstance(msg, str) else json.dumps(msg)
        text = f'{{"op": "publish", "topic": {json.dumps(topic)}, "msg": {body}}}'
        if topic in self._latch:
            self._latched[topic] = text
        for c in self._clients_now():
            if c.wants(topic):
                c.send(text)
        listeners = self._listeners.get(topic, [])
        if listeners:
            parsed = json.loads(body) if isinstance(msg, str) else msg
            for cb in listeners:
                cb(parsed)

    def _clients_now(self) -> list[_Client]:
        with self._clients_lock:
            return list(self._clients)

    # ------------------------------------------------------------------ running
    def start(self) -> int:
        """Listen and serve in background threads; returns the port."""
        try:
            from websockets.sync.server import serve
        except ImportError:
            raise RosDataError("serving rosbridge needs the 'websockets' package: pip install "
                               "'clue[ros]'") from None
        self._server = serve(self._handle, self.host, self.port, compression=None,
                             max_size=2**26, ping_interval=20, ping_timeout=60)
        self.port = int(self._server.socket.getsockname()[1])
        for target, name in ((self._server.serve_forever, "rosbridge-accept"),
                             (self._work, "rosbridge-worker")):
            t = threading.Thread(target=target, name=name, daemon=True)
            t.start()
            self._threads.append(t)
        return self.port

    def stop(self) -> None:
        if self._server is not None:
            self._server.shutdown()
            self._server = None
        for c in self._clients_now():
            c.close()
            with contextlib.suppress(Exception):  # already gone
                c.conn.close()
        self._jobs.put(None)
        for t in self._threads:
            t.join(timeout=10)
        self._threads = []

    def _work(self) -> None:
        while (job := self._jobs.get()) is not None:
            try:
                job()
            except Exception:  # a handler's bug: logged, the server goes on
                LOG.exception("rosbridge handler failed")

    # ------------------------------------------------------------------ one connection
    def _handle(self, conn: Any) -> None:
        client = _Client(conn)
        with self._clients_lock:
            self._clients.append(client)
        try:
            for raw in conn:
                if isinstance(raw, bytes):
                    self._status(client, "error", "binary messages are not supported "
                                                  "(send JSON text)")
                    continue
                try:
                    msg = json.loads(raw)
                except ValueError:
                    self._status(client, "error", "a message that is not JSON")
                    continue
                if not isinstance(msg, dict) or not isinstance(msg.get("op"), str):
                    self._status(client, "error", "a message without an 'op'")
                    continue
                self._dispatch(client, msg)
        except Exception:  # the connection broke: forget the client
            LOG.debug("rosbridge connection closed", exc_info=True)
        finally:
            client.close()
            for goal in client.goals.values():
                goal.cancelled.set()  # nobody waits for it any more
            with self._clients_lock:
                self._clients.remove(client)

    def _status(self, client: _Client, level: str, text: str, ident: Any = None) -> None:
        out: dict[str, Any] = {"op": "status", "level": level, "msg": text}
        if ident is not None:
            out["id"] = ident
        client.send(json.dumps(out))

    def _dispatch(self, client: _Client, msg: dict[str, Any]) -> None:
        op = msg["op"]
        handler = {"subscribe": self._subscribe, "unsubscribe": self._unsubscribe,
                   "advertise": self._advertise_op, "unadvertise": lambda c, m: None,
                   "publish": self._publish_op, "call_service": self._call_service,
                   "send_action_goal": self._send_goal,
                   "cancel_action_goal": self._cancel_goal}.get(op)
        if handler is None:
            self._status(client, "error", f"operation {op!r} is not supported by this "
                                          "server", msg.get("id"))
            return
        try:
            handler(client, msg)
        except (KeyError, TypeError, ValueError) as e:
            self._status(client, "error", f"{op}: malformed ({type(e).__name__}: {e})",
                         msg.get("id"))

    def _subscribe(self, client: _Client, msg: dict[str, Any]) -> None:
        topic = str(msg["topic"])
        want = msg.get("type")
        have = self._types.get(topic)
        if want and have and _plain_type(want) != _plain_type(have):
            self._status(client, "error", f"{topic} is {have}, not {want}", msg.get("id"))
            return
        ident = str(msg.get("id") or f"subscribe:{topic}")
        client.subs.setdefault(topic, {})[ident] = max(0, int(msg.get("throttle_rate") or 0))
        latched = self._latched.get(topic)
        if latched is not None:
            client.send(latched)

    def _unsubscribe(self, client: _Client, msg: dict[str, Any]) -> None:
        topic = str(msg["topic"])
        subs = client.subs.get(topic, {})
        if msg.get("id") is None:
            subs.clear()
        else:
            subs.pop(str(msg["id"]), None)

    def _advertise_op(self, client: _Client, msg: dict[str, Any]) -> None:
        topic, msgtype = str(msg["topic"]), str(msg["type"])
        have = self._types.get(topic)
        if have and _plain_type(have) != _plain_type(msgtype):
            self._status(client, "error", f"{topic} is {have}, not {msgtype}", msg.get("id"))
            return
        self._types.setdefault(topic, msgtype)

    def _publish_op(self, client: _Client, msg: dict[str, Any]) -> None:
        topic = str(msg["topic"])
        if topic not in self._types:
            self._status(client, "error", f"publish on {topic}, which nobody advertised",
                         msg.get("id"))
            return
        body = msg["msg"]
        if not isinstance(body, dict):
            raise TypeError("msg must be an object")
        self.publish(topic, body)

    def _call_service(self, client: _Client, msg: dict[str, Any]) -> None:
        name = str(msg["service"])
        ident = msg.get("id")
        args = msg.get("args") or {}

        def reply(values: Any, ok: bool) -> None:
            out: dict[str, Any] = {"op": "service_response", "service": name,
                                   "values": values, "result": ok}
            if ident is not None:
                out["id"] = ident
            client.send(json.dumps(out))

        if name not in self._services:
            reply(f"Service {name} does not exist", False)
            return
        if not isinstance(args, dict):
            reply("args must be an object of the request's fields", False)
            return
        _, handler = self._services[name]

        def job() -> None:
            try:
                values = handler(args)
            except ServiceFailed as e:
                reply(str(e), False)
                return
            except Exception as e:  # a handler's bug: the caller hears of it
                LOG.exception("service %s failed", name)
                reply(f"{type(e).__name__}: {e}", False)
                return
            reply(values, True)

        self.run_job(job)

    def _send_goal(self, client: _Client, msg: dict[str, Any]) -> None:
        name = str(msg["action"])
        ident = str(msg.get("id") or f"send_action_goal:{name}:{next(_goal_ids)}")
        args = msg.get("args") or {}
        want_feedback = bool(msg.get("feedback", False))

        def result(status: int, values: Any, ok: bool) -> None:
            client.goals.pop(ident, None)
            client.send(json.dumps({"op": "action_result", "id": ident, "action": name,
                                    "values": values, "status": status, "result": ok}))

        def feedback(values: dict[str, Any]) -> None:
            if want_feedback:
                client.send(json.dumps({"op": "action_feedback", "id": ident, "action": name,
                                        "values": values}))

        if name not in self._actions:
            result(STATUS_UNKNOWN, "No action server available", False)
            return
        if not isinstance(args, dict):
            result(STATUS_UNKNOWN, "args must be an object of the goal's fields", False)
            return
        _, handler = self._actions[name]
        goal = ActionGoal(ident, name, args, feedback)
        client.goals[ident] = goal

        def job() -> None:
            if goal.cancelled.is_set():  # cancelled while it waited its turn
                result(STATUS_CANCELED, {}, True)
                return
            try:
                status, values = handler(goal)
            except GoalRejected:
                result(STATUS_UNKNOWN, "Action goal was rejected", False)
                return
            except Exception as e:  # a handler's bug: the goal aborts, the client hears
                LOG.exception("action %s failed", name)
                result(STATUS_ABORTED, f"{type(e).__name__}: {e}", False)
                return
            result(status, values, True)

        self.run_job(job)

    def _cancel_goal(self, client: _Client, msg: dict[str, Any]) -> None:
        goal = client.goals.get(str(msg["id"]))
        if goal is not None:
            goal.cancelled.set()


_goal_ids = itertools.count(1)


def _plain_type(name: str) -> str:
    """``pkg/msg/Type`` and ROS 1's ``pkg/Type`` name the same type."""
    parts = str(name).split("/")
    return f"{parts[0]}/{parts[-1]}" if len(parts) >= 2 else str(name)
