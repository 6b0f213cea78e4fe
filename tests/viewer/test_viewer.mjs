// End-to-end test of `glossa render --html` in headless Chromium, driven over the DevTools
// protocol on a pipe (--remote-debugging-pipe: fd 3 in, fd 4 out, NUL-separated JSON), with no
// package beyond Node itself. Usage: node test_viewer.mjs VIEW.html SOUND.wav SCREENSHOT.png
// Checks: no console errors or exceptions; no request leaves the page (offline); the audio
// element's duration is the WAV's; the tract and area drawings at two times differ; the
// keyboard (arrows, space: play and pause) and the speed control act on the audio; the tract canvas shows tongue and walls and
// the spectrogram canvas shows the spectrogram; writes a screenshot of the page.
import { spawn } from "node:child_process";
import { readFileSync, writeFileSync } from "node:fs";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";

const [page, wav, shot] = process.argv.slice(2);
const failures = [];
const fail = (m) => failures.push(m);

// The WAV's duration from its header: data bytes / (channels × bytes per sample) / rate.
function wavDuration(path) {
  const b = readFileSync(path);
  let p = 12, rate = 0, align = 0;
  while (p + 8 <= b.length) {
    const id = b.toString("ascii", p, p + 4), size = b.readUInt32LE(p + 4);
    if (id === "fmt ") { rate = b.readUInt32LE(p + 12); align = b.readUInt16LE(p + 20); }
    if (id === "data") return size / align / rate;
    p += 8 + size + (size & 1);
  }
  throw new Error("no data chunk in " + path);
}

const chrome = spawn("chromium", ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
  "--disable-background-networking", "--remote-debugging-pipe", "--host-resolver-rules=MAP * ~NOTFOUND",
  "--autoplay-policy=no-user-gesture-required", "--window-size=1010,1000", "--mute-audio", "about:blank"],
  { stdio: ["ignore", "ignore", "pipe", "pipe", "pipe"] });
let stderr = "";
chrome.stderr.on("data", (d) => { stderr += d; });
const timer = setTimeout(() => { console.error("timeout\n" + stderr); chrome.kill("SIGKILL"); process.exit(1); }, 60000);

let id = 0, buffer = "";
const pending = new Map(), listeners = [];
chrome.stdio[4].on("data", (chunk) => {
  buffer += chunk.toString("utf8");
  let end;
  while ((end = buffer.indexOf("\0")) >= 0) {
    const msg = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (msg.id && pending.has(msg.id)) { pending.get(msg.id)(msg); pending.delete(msg.id); }
    else listeners.forEach((l) => l(msg));
  }
});
function send(method, params = {}, sessionId) {
  return new Promise((ok, ko) => {
    const m = { id: ++id, method, params };
    if (sessionId) m.sessionId = sessionId;
    pending.set(m.id, (r) => (r.error ? ko(new Error(method + ": " + r.error.message)) : ok(r.result)));
    chrome.stdio[3].write(JSON.stringify(m) + "\0");
  });
}
const once = (method) => new Promise((ok) => listeners.push((m) => { if (m.method === method) ok(m.params); }));

listeners.push((m) => {
  if (m.method === "Runtime.exceptionThrown") fail("exception: " + JSON.stringify(m.params.exceptionDetails.exception?.description ?? m.params.exceptionDetails.text));
  if (m.method === "Runtime.consoleAPICalled" && (m.params.type === "error" || m.params.type === "warning"))
    fail("console " + m.params.type + ": " + m.params.args.map((a) => a.value ?? a.description).join(" "));
  if (m.method === "Log.entryAdded" && m.params.entry.level === "error") fail("log error: " + m.params.entry.text);
  if (m.method === "Network.requestWillBeSent" && !/^(file|data):/.test(m.params.request.url))
    fail("network request: " + m.params.request.url);
});

try {
  const { targetInfos } = await send("Target.getTargets");
  const target = targetInfos.find((t) => t.type === "page");
  const { sessionId: s } = await send("Target.attachToTarget", { targetId: target.targetId, flatten: true });
  for (const d of ["Runtime", "Log", "Page", "Network"]) await send(d + ".enable", {}, s);
  const loaded = once("Page.loadEventFired");
  await send("Page.navigate", { url: pathToFileURL(resolve(page)).href }, s);
  await loaded;
  const run = async (expr) => {
    const r = await send("Runtime.evaluate", { expression: expr, awaitPromise: true, returnByValue: true }, s);
    if (r.exceptionDetails) throw new Error(expr + ": " + r.exceptionDetails.exception?.description);
    return r.result.value;
  };
  // Waits for metadata, seeks, lets the page redraw, returns what the canvases show.
  await run(`window.at = async (t) => {
      const a = document.getElementById("audio");
      if (a.readyState < 1) await new Promise((ok) => a.addEventListener("loadedmetadata", ok, { once: true }));
      await new Promise((ok) => { a.addEventListener("seeked", ok, { once: true }); a.currentTime = t; });
      await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
      return { tract: document.getElementById("tract").toDataURL(), area: document.getElementById("area").toDataURL(),
               spec: document.getElementById("spec").toDataURL(), t: a.currentTime };
    };
    // Counts a canvas's pixels near a colour (within 16 per channel).
    window.count = (id, rgb) => {
      const c = document.getElementById(id), d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if (Math.abs(d[i] - rgb[0]) < 16 && Math.abs(d[i + 1] - rgb[1]) < 16 && Math.abs(d[i + 2] - rgb[2]) < 16) ++n;
      return n;
    };
    // Pixels of the spectrogram's plot area that are neither white nor the drawn overlays.
    window.greys = () => {
      const c = document.getElementById("spec"), d = c.getContext("2d").getImageData(60, 15, c.width - 80, c.height - 90).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] === d[i + 1] && d[i] === d[i + 2] && d[i] > 20 && d[i] < 235) ++n;
      return n;
    };
    true`);
  const duration = await run(`(async () => { const a = document.getElementById("audio");
      if (a.readyState < 1) await new Promise((ok) => a.addEventListener("loadedmetadata", ok, { once: true }));
      return a.duration; })()`);
  const expected = wavDuration(wav);
  if (!(Math.abs(duration - expected) < 1e-3)) fail(`audio duration ${duration} s, the WAV's ${expected} s`);
  const a = await run("at(0.05)"), b = await run("at(0.31)");
  if (a.tract === b.tract) fail("the tract drawing at 0.05 s and 0.31 s is the same");
  if (a.area === b.area) fail("the area function at 0.05 s and 0.31 s is the same");
  if (a.spec === b.spec) fail("the spectrogram cursor did not move");
  const tongue = await run("count('tract', [0xf4, 0xd9, 0xd0])"), walls = await run("count('tract', [0x1f, 0x3a, 0x93])");
  const surface = await run("count('tract', [0xc0, 0x39, 0x2b])"), greys = await run("greys()");
  if (tongue < 20000) fail(`tongue mesh: ${tongue} pixels`);
  if (walls < 500) fail(`walls: ${walls} pixels`);
  if (surface < 300) fail(`tongue surface: ${surface} pixels`);
  if (greys < 5000) fail(`spectrogram: ${greys} grey pixels`);
  // The keyboard: → one frame later; ↓ slower; space plays.
  const key = async (key, code) => {
    for (const type of ["keyDown", "keyUp"])
      await send("Input.dispatchKeyEvent", { type, key, code, windowsVirtualKeyCode: { ArrowRight: 39, ArrowDown: 40, " ": 32 }[key], text: key === " " ? " " : undefined }, s);
  };
  const t0 = (await run("at(0.2)")).t;
  await key("ArrowRight", "ArrowRight");
  const t1 = await run(`new Promise((ok) => setTimeout(() => ok(document.getElementById("audio").currentTime), 200))`);
  if (!(t1 > t0 + 0.004)) fail(`→ moved the time from ${t0} to ${t1} s`);
  for (let i = 0; i < 12; ++i) await key("ArrowDown", "ArrowDown");
  const rate = await run(`document.getElementById("audio").playbackRate`);
  if (Math.abs(rate - 0.1) > 1e-9) fail(`↓ ×12: playbackRate ${rate}, expected 0.1 (the slowest)`);
  // Space plays (at 0.1×, from 0.2 s) and the clock moves the drawing; space again pauses.
  const before = await run("at(0.2)");
  await key(" ", "Space");
  const playing = await run(`new Promise((ok) => setTimeout(() => { const a = document.getElementById("audio");
      ok({ paused: a.paused, t: a.currentTime, tract: document.getElementById("tract").toDataURL() }); }, 600))`);
  if (playing.paused || !(playing.t > 0.2)) fail(`space: paused ${playing.paused}, time ${playing.t} s`);
  if (playing.tract === before.tract) fail("playing did not redraw the tract");
  await key(" ", "Space");
  const paused = await run(`new Promise((ok) => setTimeout(() => ok(document.getElementById("audio").paused), 100))`);
  if (!paused) fail("space again did not pause");
  console.log(JSON.stringify({ duration, expected, tongue, walls, surface, greys, t0, t1, rate, played_to: playing.t }));
  await run("at(0.31)");
  const png = await send("Page.captureScreenshot", { format: "png", captureBeyondViewport: true }, s);
  writeFileSync(shot, Buffer.from(png.data, "base64"));
} catch (e) {
  fail(String(e.stack || e));
}
clearTimeout(timer);
chrome.kill("SIGKILL");
if (failures.length) { console.error(failures.join("\n")); process.exit(1); }
console.log("viewer: all checks passed");
