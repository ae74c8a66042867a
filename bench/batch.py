#!/usr/bin/env python3
"""POST /v1/batch throughput (issue 15): a batch of LINES default-table lines, each with its own
speed list (as bench/varied.lua sends), RUNS times. Throughput is timed with curl (its output
to /dev/null: a Python reader of the 120 MB of answers would take the cores it measures); the
time to the first answer line with a Python client that reads it and hangs up. Prints tables/s
(median over runs) and the first line's p50 and p99.

  python3 bench/batch.py PORT [LINES] [RUNS] [csv]

With `csv` the batch is asked for `Accept: text/csv` (one CSV, a record per line, method, speed
and mode) and only its throughput is timed.
"""

import http.client
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def body(lines, seed):
    out = []
    for n in range(lines):
        counter = seed * lines + n
        speeds = [((counter * 7 + i) % 20000) / 1000.0 for i in range(1, 8)]
        out.append(json.dumps({"speed_ratios": speeds}, separators=(",", ":")))
    return ("\n".join(out) + "\n").encode()


def throughput(port, path, lines, check, csv=False):
    target = path + ".out" if check else "/dev/null"
    accept = "text/csv" if csv else "application/x-ndjson"
    out = subprocess.run(
        ["curl", "-sS", "-X", "POST", f"http://127.0.0.1:{port}/v1/batch", "-H",
         "content-type: application/x-ndjson", "-H", f"accept: {accept}", "--data-binary",
         f"@{path}", "-o", target, "-w", "%{http_code} %{time_total}"],
        check=True, capture_output=True, text=True).stdout
    status, seconds = out.split()
    assert status == "200", out
    if check and csv:  # every line's records, all 200: 14 modes x 7 speeds per default table
        with open(target, "rb") as f:
            records = f.read().splitlines()[1:]
        assert len(records) == 98 * lines and all(r.split(b",")[1] == b"200" for r in records)
    elif check:  # every line answered, and answered 200 (the first run; the others time only)
        with open(target, "rb") as f:
            answers = f.read()
        assert answers.count(b"\n") == lines and answers.count(b',"status":200,"body":') == lines
    return lines / float(seconds)


def first_line(port, data):
    conn = http.client.HTTPConnection("127.0.0.1", port)
    start = time.perf_counter()
    conn.putrequest("POST", "/v1/batch")
    conn.putheader("content-type", "application/x-ndjson")
    conn.putheader("content-length", str(len(data)))
    conn.endheaders()
    conn.send(data)
    response = conn.getresponse()
    assert response.status == 200, response.status
    line = response.readline()
    elapsed = time.perf_counter() - start
    assert line.startswith(b'{"line":1,"status":200,'), line[:80]
    conn.close()
    return elapsed


def main():
    port = int(sys.argv[1])
    lines = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 10
    csv = len(sys.argv) > 4 and sys.argv[4] == "csv"
    rates, firsts = [], []
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "batch.ndjson")
        for r in range(runs):
            data = body(lines, r)
            with open(path, "wb") as f:
                f.write(data)
            rates.append(throughput(port, path, lines, r == 0, csv))
            if csv:
                continue
            firsts.append(first_line(port, body(lines, runs + r)))
            time.sleep(0.2)  # the abandoned batch stops at its next charge
    if csv:
        print(json.dumps({"lines": lines, "runs": runs, "accept": "text/csv",
                          "tables_per_second": statistics.median(rates)}))
        return
    firsts.sort()
    p99 = firsts[min(len(firsts) - 1, int(round(0.99 * (len(firsts) - 1))))]
    print(json.dumps({"lines": lines, "runs": runs, "tables_per_second": statistics.median(rates),
                      "first_line_p50_ms": 1e3 * statistics.median(firsts),
                      "first_line_p99_ms": 1e3 * p99}))


if __name__ == "__main__":
    main()
