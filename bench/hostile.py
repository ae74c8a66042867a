"""Hostile clients against a running spinmodes (issue 13): figures for bench/README.md.

    python3 bench/hostile.py PORT PID

Prints, one JSON line each:
  probe      /healthz latency (p50, p99 ms) alone, and while two connections send back to back
             the costliest request solved inline, then the ten-order Campbell diagram;
  slowloris  connections still open 12 s after 2,000 clients each sent half a header;
  idle       whether a new client is served while `max_connections` idle connections are held;
  readers    peak RSS (MiB) of the server while 40 clients never read a 20 MB answer;
  endless_batch_line  bytes a client got the server to read of one batch line that never
             ends (20 s at most), the server's CPU seconds, and whether it answered and closed;
  unread_batch  RSS (MiB) before, at the peak and after the client left, for a batch of 64
             lines with 20 MB answers each that the client never reads (20 s).
"""

import asyncio
import json
import os
import resource
import sys
import time

soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))

PORT = int(sys.argv[1])
PID = int(sys.argv[2])
HOST = "127.0.0.1"


def rss_mib():
    with open(f"/proc/{PID}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return 0.0


def cpu_seconds():
    with open(f"/proc/{PID}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def request(method, path, body=b""):
    head = f"{method} {path} HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\n"
    head += f"content-length: {len(body)}\r\n\r\n"
    return head.encode() + body


async def exchange(reader, writer, data):
    writer.write(data)
    await writer.drain()
    head = await reader.readuntil(b"\r\n\r\n")
    length = 0
    for line in head.split(b"\r\n"):
        if line.lower().startswith(b"content-length:"):
            length = int(line.split(b":")[1])
    await reader.readexactly(length)
    return head.split(b" ")[1]


async def probe(n):
    reader, writer = await asyncio.open_connection(HOST, PORT)
    times = []
    for _ in range(n):
        start = time.perf_counter()
        await exchange(reader, writer, request("GET", "/healthz"))
        times.append((time.perf_counter() - start) * 1e3)
        await asyncio.sleep(0.005)
    writer.close()
    times.sort()
    return {"p50_ms": round(times[len(times) // 2], 3), "p99_ms": round(times[int(len(times) * 0.99)], 3)}


async def flood(path, body, stop):
    reader, writer = await asyncio.open_connection(HOST, PORT)
    sent = 0
    while not stop.is_set():
        await exchange(reader, writer, request("POST", path, body))
        sent += 1
    writer.close()
    return sent


def flood_process(path, body, seconds, sent):
    """One flooding connection in its own process (so that the probe's event loop measures
    the server, not the flood's parsing)."""
    async def run():
        stop = asyncio.Event()
        asyncio.get_running_loop().call_later(seconds, stop.set)
        sent.value = await flood(path, body, stop)
    asyncio.run(run())


async def probe_beside(path, body):
    import multiprocessing
    counts = [multiprocessing.Value("i", 0) for _ in range(2)]
    floods = [multiprocessing.Process(target=flood_process, args=(path, body, 6.0, c)) for c in counts]
    for f in floods:
        f.start()
    await asyncio.sleep(0.5)
    loaded = await probe(400)
    for f in floods:
        f.join()
    loaded["flood_requests"] = sum(c.value for c in counts)
    return loaded


async def probe_under_inline_floods():
    alone = await probe(400)
    # The costliest request still solved inline: the default table at 100 speeds, estimate
    # 1.95e6 units (builds 3.4e5 + 1.6e4 per speed) under inline_work 2e6.
    inline = json.dumps({"speed_ratios": [0.1 * i for i in range(100)]}).encode()
    # The default Campbell diagram with ten orders: inline before its crossing search was
    # charged (3 s per request then), on the pool now.
    campbell = json.dumps({"excitation_orders": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}).encode()
    print(json.dumps({"probe": {"alone": alone,
                                "worst_inline": await probe_beside("/v1/frequencies", inline),
                                "campbell_ten_orders": await probe_beside("/v1/campbell", campbell)}}))


async def slowloris():
    conns = []
    for _ in range(2000):
        try:
            r, w = await asyncio.open_connection(HOST, PORT)
            w.write(b"GET /healthz HTTP/1.1\r\nhost: x\r\nx-slow: ")
            conns.append((r, w))
        except OSError:
            break
    await asyncio.sleep(12)
    open_ = 0
    for r, w in conns:
        try:
            w.write(b"a")
            await w.drain()
            data = await asyncio.wait_for(r.read(1), 0.01)
            if data:
                open_ += 1
        except asyncio.TimeoutError:
            open_ += 1
        except (OSError, ConnectionError):
            pass
        w.close()
    print(json.dumps({"slowloris": {"opened": len(conns), "open_after_12_s": open_}}))


async def idle_lockout(cap):
    held = []
    for _ in range(cap):
        r, w = await asyncio.open_connection(HOST, PORT)
        await exchange(r, w, request("GET", "/healthz"))
        held.append(w)
    start = time.perf_counter()
    r, w = await asyncio.open_connection(HOST, PORT)
    status = await exchange(r, w, request("GET", "/healthz"))
    print(json.dumps({"idle": {"held": cap, "newcomer_status": status.decode(),
                                "ms": round((time.perf_counter() - start) * 1e3, 2)}}))
    for w in held:
        w.close()


async def readers():
    body = json.dumps({"dimensionless": {"nu": 1},
                       "methods": [{"method": "fem", "elements": 400}, {"method": "fem", "elements": 401}],
                       "speed_ratios": list(range(10)), "num_frequencies": 50,
                       "mode_shape_stations": 1001}).encode()
    base = rss_mib()
    conns = []
    for _ in range(40):
        r, w = await asyncio.open_connection(HOST, PORT)
        w.write(request("POST", "/v1/mode-shapes", body))
        conns.append(w)
    peak = base
    for _ in range(300):
        peak = max(peak, rss_mib())
        await asyncio.sleep(0.1)
    print(json.dumps({"readers": {"clients": 40, "rss_before_mib": round(base), "peak_rss_mib": round(peak)}}))
    for w in conns:
        w.close()


BATCH_HEAD = (b"POST /v1/batch HTTP/1.1\r\nhost: x\r\ncontent-type: application/x-ndjson\r\n"
              b"transfer-encoding: chunked\r\n\r\n")


async def endless_batch_line():
    """Issue 24 item 1: one line with no newline, sent as fast as the server reads it."""
    r, w = await asyncio.open_connection(HOST, PORT)
    w.write(BATCH_HEAD)
    block = b" " * (1 << 20)
    chunk = f"{len(block):x}\r\n".encode() + block + b"\r\n"
    cpu, sent, start = cpu_seconds(), 0, time.perf_counter()
    closed = False
    while time.perf_counter() - start < 20:
        try:
            w.write(chunk)
            await asyncio.wait_for(w.drain(), 2)
            sent += len(block)
        except asyncio.TimeoutError:
            continue
        except (OSError, ConnectionError):
            closed = True
            break
    answer = b""
    try:
        answer = await asyncio.wait_for(r.read(1 << 16), 2)
    except (asyncio.TimeoutError, OSError, ConnectionError):
        pass
    w.close()
    print(json.dumps({"endless_batch_line": {
        "seconds": round(time.perf_counter() - start, 1), "bytes_sent": sent,
        "server_cpu_s": round(cpu_seconds() - cpu, 2), "closed": closed,
        "answered_413": b'"status":413' in answer}}))


async def unread_batch():
    """Issue 24 item 2: 64 lines with 20 MB answers each, never read."""
    line = json.dumps({"dimensionless": {"nu": 1},
                       "methods": [{"method": "fem", "elements": 400}, {"method": "fem", "elements": 401}],
                       "speed_ratios": list(range(10)), "num_frequencies": 50,
                       "mode_shapes": True, "mode_shape_stations": 1001}).encode() + b"\n"
    body = line * 64
    base = rss_mib()
    r, w = await asyncio.open_connection(HOST, PORT)
    w.write(BATCH_HEAD + f"{len(body):x}\r\n".encode() + body + b"\r\n0\r\n\r\n")
    peak = base
    for _ in range(200):
        peak = max(peak, rss_mib())
        await asyncio.sleep(0.1)
    w.close()
    await asyncio.sleep(5)
    print(json.dumps({"unread_batch": {"lines": 64, "rss_before_mib": round(base),
                                       "peak_rss_mib": round(peak), "rss_after_leaving_mib": round(rss_mib())}}))


async def main():
    methods = json.loads(
        await asyncio.to_thread(lambda: __import__("urllib.request").request.urlopen(
            f"http://{HOST}:{PORT}/v1/methods").read()))
    cap = methods["limits"]["max_connections"]
    await probe_under_inline_floods()
    await slowloris()
    await idle_lockout(cap)
    await readers()
    await endless_batch_line()
    await unread_batch()


asyncio.run(main())
