// Headless-Chromium check of the viewer (issue 8): starts `icetank view` on a free port, opens the page,
// and checks that the result loads, floes are drawn (pixels of the floe colour in the WebGL canvas) and that
// playback advances; saves a screenshot.
//
//   node test/viewer_test.mjs ICETANK_BINARY RESULT.h5 [SCREENSHOT.png [CONTACTS]]
//
// With CONTACTS (the vessel contacts of the last snapshot, from the file): the End key shows the last
// snapshot, whose contacts must all be drawn as arrows.
//
// Needs Debian's `chromium` (/usr/bin/chromium) and `npm ci` in apps/viewer (playwright-core).
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";

const [bin, result, shot = "viewer.png", contacts] = process.argv.slice(2);
if (!bin || !result) {
  console.error("usage: node test/viewer_test.mjs ICETANK_BINARY RESULT.h5 [SCREENSHOT.png]");
  process.exit(2);
}
function check(ok, what) {
  if (!ok) throw new Error("FAILED: " + what);
  console.log("ok: " + what);
}

const server = spawn(bin, ["view", result, "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
let browser = null;
try {
  const url = await new Promise((resolve, reject) => {
    server.stdout.on("data", (d) => {
      const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(String(d));
      if (m) resolve(m[0]);
    });
    server.on("exit", (code) => reject(new Error(`icetank view exited with ${code}`)));
    setTimeout(() => reject(new Error("icetank view printed no address within 20 s")), 20000);
  });
  console.log("serving at " + url);
  browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-dev-shm-usage",
           "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.icetankViewer && (window.icetankViewer.ready || window.icetankViewer.error),
                             null, { timeout: 90000 });
  const s0 = await page.evaluate(() => ({ ...window.icetankViewer }));
  check(!s0.error, `the result loads (${s0.error || "no error"})`);
  check(s0.snapshotCount > 1, `it has several snapshots (${s0.snapshotCount})`);
  check(s0.floesDrawn > 0, `floes are in the scene (${s0.floesDrawn})`);
  await page.waitForTimeout(500);
  const ice = await page.evaluate(() => {
    const c = document.querySelector("#scene canvas");
    const g = document.createElement("canvas");
    g.width = c.width;
    g.height = c.height;
    const x = g.getContext("2d");
    x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, g.width, g.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 215 && d[i + 1] > 215 && d[i + 2] > 215) ++n;
    return n / (d.length / 4);
  });
  check(ice > 0.005, `floe-coloured pixels cover part of the view (${(100 * ice).toFixed(1)} %)`);
  await page.click("#play");
  // The state is taken in the same evaluation that sees it advance: playback wraps around to snapshot 0 at the
  // end, and on a loaded machine a second evaluation can come late enough to see it wrapped (a flaky failure).
  const advanced = await page.waitForFunction(
      (i) => (window.icetankViewer.snapshotIndex > i ? { ...window.icetankViewer } : null), s0.snapshotIndex,
      { timeout: 20000 });
  const s1 = await advanced.jsonValue();
  check(s1.snapshotIndex > s0.snapshotIndex && s1.time_s > s0.time_s,
        `playback advances (snapshot ${s0.snapshotIndex} -> ${s1.snapshotIndex}, t ${s0.time_s} -> ${s1.time_s} s)`);
  if (contacts !== undefined) {
    await page.keyboard.press("End");
    const s2 = await page.evaluate(() => ({ ...window.icetankViewer }));
    check(s2.snapshotIndex === s2.snapshotCount - 1 && s2.contactsDrawn === Number(contacts) && s2.contactsDrawn > 0,
          `the last snapshot's ${contacts} vessel contacts are drawn as arrows (${s2.contactsDrawn})`);
    await page.waitForTimeout(300);
  }
  await page.screenshot({ path: shot });
  console.log("screenshot " + shot);
  check(errors.length === 0, `no page errors (${errors.join("; ")})`);
} finally {
  if (browser) await browser.close();
  server.kill();
}
