#!/usr/bin/env python3
"""nonreader.py -- a websocket client of /events that stops reading.

    python3 tests/web/nonreader.py PORT TOKEN

Connects with a 2 KB receive buffer, opens the stream, says "ready" and
reads nothing more until a line comes on standard input; then reads what
the server sent, until it is quiet for a second, and says "resync N" when
{"type":"resync"} was among the N bytes, else "no-resync N".  For
tests/web/slow.pl: the server must not wait for this client.
"""
import select
import socket
import sys

port, token = int(sys.argv[1]), sys.argv[2]
s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 2048)
s.connect(('127.0.0.1', port))
s.sendall(('GET /events HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nUpgrade: websocket\r\n'
           'Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n'
           'Sec-WebSocket-Version: 13\r\nX-RVG-Token: %s\r\n\r\n' % (port, token)).encode())
head = b''
while b'\r\n\r\n' not in head:
    b = s.recv(1)
    if not b:
        break
    head += b
print('ready' if head.startswith(b'HTTP/1.1 101') else 'refused', flush=True)
sys.stdin.readline()
s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)   # now read it quickly
data = b''
while select.select([s], [], [], 1.0)[0]:
    b = s.recv(65536)
    if not b:
        break
    data += b
print('%s %d' % ('resync' if b'{"type":"resync"}' in data else 'no-resync', len(data)), flush=True)
