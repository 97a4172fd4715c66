#!/usr/bin/python3
"""Attacks `icetank view` (issue 15) on loopback and checks that it gives nothing away and keeps serving.

usage: view_server_test.py ICETANK_BINARY

Builds a throw-away viewer folder (index.html, viewer.js, stand-ins for node_modules/three and h5wasm, and
symbolic links that point out of it), starts the server on a free port with --max-seconds as a backstop,
then sends: a foreign Host (DNS rebinding), traversal in every spelling, NUL and control bytes, 256- and
10 000-character paths, an idle client beside a normal one, a client trickling its header, 200 parallel
requests, methods other than GET/HEAD and an oversized header. Finally SIGTERM must end the server with exit
status 0. Python standard library only; every socket has a timeout, so the test always ends by itself.
"""
import concurrent.futures
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

SECRET = b"SECRET-OUTSIDE-THE-VIEWER-FOLDER"
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


def request(port, raw, timeout=5.0):
    """Sends raw bytes, returns (status code or None, whole response); (None, b"") when nobody listens."""
    try:
        s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    except OSError:
        return None, b""
    with s:
        try:
            s.sendall(raw)
        except OSError:
            pass
        data = b""
        while True:
            try:
                chunk = s.recv(65536)
            except (ConnectionResetError, socket.timeout):
                break
            if not chunk:
                break
            data += chunk
    try:
        code = int(data.split(b" ", 2)[1])
    except (IndexError, ValueError):
        code = None
    return code, data


def get(port, target, method="GET", extra=b"", host=None):
    host = ("127.0.0.1:%d" % port).encode() if host is None else host
    return request(port, method.encode() + b" " + target + b" HTTP/1.1\r\nHost: " + host + b"\r\n" + extra + b"\r\n")


def make_viewer(root):
    viewer = os.path.join(root, "viewer")
    for d in ("node_modules/three/build", "node_modules/h5wasm/dist/esm", "test"):
        os.makedirs(os.path.join(viewer, d))
    files = {"index.html": b"<html>icetank viewer</html>", "viewer.js": b"// viewer",
             "node_modules/three/build/three.module.js": b"// three", "package.json": b"{}",
             "node_modules/h5wasm/dist/esm/hdf5_hl.js": b"// h5wasm", "test/private.txt": b"not served"}
    for name, body in files.items():
        with open(os.path.join(viewer, name), "wb") as f:
            f.write(body)
    with open(os.path.join(root, "secret.txt"), "wb") as f:
        f.write(SECRET)
    # Links inside the served tree that lead out of it, or to an unlisted file of the folder.
    os.symlink(os.path.join(root, "secret.txt"), os.path.join(viewer, "node_modules/three/secret.js"))
    os.symlink("/etc", os.path.join(viewer, "node_modules/three/etc"))
    os.symlink(root, os.path.join(viewer, "node_modules/h5wasm/up"))
    os.symlink(os.path.join(viewer, "test/private.txt"), os.path.join(viewer, "node_modules/three/private.js"))
    result = os.path.join(root, "result.h5")
    with open(result, "wb") as f:
        f.write(b"\x89HDF\r\n\x1a\n" + bytes(range(256)) * 64)
    return viewer, result


def trickle(port, out):
    """A slow client: one byte of a never-ending header every 0.4 s, for at most 12 s."""
    t0 = time.monotonic()
    with socket.create_connection(("127.0.0.1", port), timeout=0.4) as s:
        s.sendall(b"GET / HTTP/1.1\r\nX-Slow: ")
        for _ in range(30):
            try:
                s.sendall(b"z")
                data = s.recv(4096)   # waits 0.4 s for the server's answer
                out["reply"] = data
                break
            except socket.timeout:
                continue
            except (BrokenPipeError, ConnectionResetError):
                break
    out["after_s"] = time.monotonic() - t0


def leaked(data):
    return SECRET in data or b"root:" in data or b"not served" in data


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as root:
        viewer, result = make_viewer(root)
        server = subprocess.Popen([binary, "view", result, "--port", "0", "--viewer-dir", viewer,
                                   "--max-seconds", "120"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        try:
            line = server.stdout.readline().decode()
            port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
            print("server: " + line.strip(), flush=True)
            attack(port, result)
        finally:
            server.send_signal(signal.SIGTERM)
            try:
                rc = server.wait(timeout=5)
                check(rc == 0, "SIGTERM ends the server with exit status 0 (got %s)" % rc)
            except subprocess.TimeoutExpired:
                server.kill()
                check(False, "SIGTERM ends the server within 5 s")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def attack(port, result):
    code, data = get(port, b"/")
    check(code == 200 and b"icetank viewer" in data, "GET / serves index.html")
    code, data = get(port, b"/node_modules/three/build/three.module.js")
    check(code == 200 and b"text/javascript" in data, "the page's libraries are served as JavaScript")
    with open(result, "rb") as f:
        body = f.read()
    code, data = get(port, b"/result.h5")
    check(code == 200 and data.endswith(body), "GET /result.h5 serves the result file whole")
    code, data = get(port, b"/", method="HEAD")
    check(code == 200 and data.endswith(b"\r\n\r\n"), "HEAD / answers the header alone")

    # ---- DNS rebinding: a page of another site, resolved to 127.0.0.1, must not read the result ----
    code, data = get(port, b"/result.h5", host=b"evil.example:%d" % port)
    check(code == 403 and body not in data, "Host: evil.example gets 403")
    code, _ = get(port, b"/result.h5", host=b"LocalHost:%d" % port)
    check(code == 200, "Host: localhost:PORT is served")
    code, _ = request(port, b"GET /result.h5 HTTP/1.0\r\n\r\n")
    check(code == 200, "an HTTP/1.0 request without Host is served")

    # ---- traversal, every spelling; nothing outside the page's own files ----
    targets = [b"//etc/passwd", b"///etc/passwd", b"/../../etc/passwd", b"/../secret.txt", b"/./../secret.txt",
               b"/%2e%2e/%2e%2e/etc/passwd", b"/%2E%2E/secret.txt", b"/..%2f..%2fetc%2fpasswd", b"/%2Fetc%2Fpasswd",
               b"/%2f%2fetc/passwd", b"/..\\..\\etc\\passwd", b"/%5c..%5csecret.txt", b"/index.html%00.png",
               b"/%00/etc/passwd", b"/node_modules/three/../../../secret.txt", b"/node_modules/three/secret.js",
               b"/node_modules/three/etc/passwd", b"/node_modules/h5wasm/up/secret.txt",
               b"/node_modules/three/private.js", b"/test/private.txt", b"/package.json", b"/%252e%252e/secret.txt",
               b"/node_modules/%2e%2e/%2e%2e/secret.txt", b"http://127.0.0.1/etc/passwd", b"/etc/passwd",
               b"/%", b"/%zz", b"/\x01", b"*"]
    for t in targets:
        code, data = get(port, t)
        check(code in (400, 404) and not leaked(data), "%r gets %s (400 or 404, nothing leaked)" % (t, code))

    # ---- long paths: answered, and the server lives on ----
    for n in (255, 256, 300, 4000):
        code, _ = get(port, b"/" + b"a" * n)
        check(code in (404, 414), "a %d-character path component gets %s" % (n, code))
    code, _ = get(port, b"/node_modules/three/" + b"b" * 256 + b"/x.js")
    check(code == 404, "a 256-character component inside a served folder gets 404")
    code, _ = get(port, b"/" + b"c" * 10000)
    check(code == 431, "a 10 000-character path gets 431 (header larger than 8 KiB), got %s" % code)
    code, _ = get(port, b"/" + b"d/" * 1500)
    check(code == 414, "a 3000-character target gets 414, got %s" % code)

    # ---- methods and header size ----
    for m in ("POST", "PUT", "DELETE", "OPTIONS", "TRACE", "CONNECT", "get"):
        code, data = get(port, b"/", method=m)
        check(code == 405 and b"Allow: GET, HEAD" in data, "%s gets 405" % m)
    code, _ = get(port, b"/", extra=b"X-Big: " + b"y" * 20000 + b"\r\n")
    check(code == 431, "a 20 KB header gets 431, got %s" % code)
    code, _ = request(port, b"GARBAGE\r\n\r\n")
    check(code == 400, "a malformed request line gets 400, got %s" % code)

    # ---- an idle client does not hold up a normal one ----
    idle = socket.create_connection(("127.0.0.1", port), timeout=10)
    idle.sendall(b"GET / HTTP/1.1\r\n")   # never finishes its header
    trickle_result = {}
    trickler = threading.Thread(target=trickle, args=(port, trickle_result))
    trickler.start()
    time.sleep(0.2)
    t0 = time.monotonic()
    code, _ = get(port, b"/index.html")
    dt = time.monotonic() - t0
    check(code == 200 and dt < 1.0, "a normal client beside an idle one is served in %.3f s" % dt)
    t0 = time.monotonic()
    reply = b""
    try:
        while True:
            chunk = idle.recv(4096)
            if not chunk:
                break
            reply += chunk
    except (socket.timeout, ConnectionResetError):
        pass
    idle.close()
    dt = time.monotonic() - t0
    check(reply.startswith(b"HTTP/1.0 408") and dt < 7.0, "the idle client is dropped with 408 after %.1f s" % dt)
    trickler.join(timeout=15)
    check(trickle_result.get("reply", b"").startswith(b"HTTP/1.0 408") and trickle_result.get("after_s", 99) < 7.0,
          "a client sending one header byte every 0.4 s is dropped with 408 after %.1f s (a deadline for the whole "
          "header, not per read)" % trickle_result.get("after_s", -1))

    # ---- 200 parallel requests, all answered ----
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=200) as pool:
        codes = list(pool.map(lambda k: get(port, b"/viewer.js?k=%d" % k)[0], range(200)))
    dt = time.monotonic() - t0
    check(codes.count(200) == 200, "200 parallel requests: %d answered 200 in %.2f s" % (codes.count(200), dt))

    code, _ = get(port, b"/")
    check(code == 200, "the server still serves after the attacks")


if __name__ == "__main__":
    sys.exit(main())
