#!/usr/bin/env python3
"""A live-view client that falls behind for sure: it opens a
foxglove.websocket.v1 connection to 127.0.0.1:PORT with a small, fixed
kernel receive buffer (SO_RCVBUF set before connect, so the kernel does not
autotune it), subscribes to the given channel ids, prints "subscribed" and
then never reads again. A client in Node cannot fix its receive buffer; one
whose buffer autotunes may swallow a whole short run, and the server then
rightly drops nothing. Stopped by the test (SIGTERM/SIGKILL).
Usage: stalled_client.py PORT CHANNEL_ID[,CHANNEL_ID...]
"""
import base64
import json
import os
import socket
import struct
import sys
import time

RECEIVE_BUFFER_BYTES = 4096


def fail(message):
    print(f"stalled_client.py: {message}", file=sys.stderr, flush=True)
    sys.exit(1)


def client_frame(text):
    """A masked text frame, as a client must send it (RFC 6455 5.2)."""
    payload = text.encode()
    head = bytes([0x81])
    if len(payload) < 126:
        head += bytes([0x80 | len(payload)])
    elif len(payload) < 65536:
        head += bytes([0x80 | 126]) + struct.pack("!H", len(payload))
    else:
        head += bytes([0x80 | 127]) + struct.pack("!Q", len(payload))
    mask = os.urandom(4)
    return head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload))


def main():
    if len(sys.argv) != 3:
        fail("usage: stalled_client.py PORT CHANNEL_ID[,CHANNEL_ID...]")
    port = int(sys.argv[1])
    ids = [int(c) for c in sys.argv[2].split(",") if c]
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, RECEIVE_BUFFER_BYTES)
    s.settimeout(10)
    s.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
               "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n").encode())
    head = b""
    while b"\r\n\r\n" not in head:
        chunk = s.recv(1024)
        if not chunk:
            fail("connection closed during the handshake")
        head += chunk
    status = head.split(b"\r\n", 1)[0]
    if b" 101 " not in status + b" ":
        fail(f"handshake refused: {status.decode(errors='replace')}")
    subscribe = {"op": "subscribe", "subscriptions": [{"id": 100 + i, "channelId": c} for i, c in enumerate(ids)]}
    s.sendall(client_frame(json.dumps(subscribe)))
    print(f"subscribed to {len(ids)} channels", flush=True)
    while True:  # never reads again: the server's frames pile up and are dropped
        time.sleep(3600)


if __name__ == "__main__":
    main()
