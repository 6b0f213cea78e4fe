// glossa's offline viewer: animates the tongue, the walls and the area function from the audio
// element's clock, and moves a cursor over the spectrogram. The page holds everything (data as
// JSON in <script id="glossa-data">, the sound as a data: URI); it fetches nothing.
"use strict";
(function () {
  const D = JSON.parse(document.getElementById("glossa-data").textContent);
  const audio = document.getElementById("audio");
  const tract = document.getElementById("tract"), area = document.getElementById("area");
  const spec = document.getElementById("spec");
  const scrub = document.getElementById("scrub"), speed = document.getElementById("speed");
  const play = document.getElementById("play"), clock = document.getElementById("clock");
  const speedLabel = document.getElementById("speed-label");
  const specImage = new Image();
  specImage.src = D.spectrogram.uri;
  scrub.max = D.duration_s;

  // The frame pair around t and the weight of the later one (frames every D.frames.t step).
  function framesAt(t) {
    const ts = D.frames.t;
    if (t <= ts[0]) return [0, 0, 0];
    if (t >= ts[ts.length - 1]) return [ts.length - 1, ts.length - 1, 0];
    let lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (ts[m] <= t) lo = m; else hi = m; }
    return [lo, hi, (t - ts[lo]) / (ts[hi] - ts[lo])];
  }
  function nodesAt(t) {
    const [a, b, u] = framesAt(t), A = D.frames.nodes[a], B = D.frames.nodes[b];
    return A.map((v, i) => v + u * (B[i] - v));
  }
  // Data (mm) → canvas pixels, one scale on both axes.
  function mapper(c, x0, x1, y0, y1, pad) {
    const s = Math.min((c.width - 2 * pad) / (x1 - x0), (c.height - 2 * pad) / (y1 - y0));
    return { X: (x) => pad + (x - x0) * s, Y: (y) => c.height - pad - (y - y0) * s, s: s };
  }
  function drawTract(t) {
    const g = tract.getContext("2d"), e = D.extent;
    const m = mapper(tract, e.x0, e.x1, e.y0, e.y1, 30), n = nodesAt(t);
    g.fillStyle = "#fff"; g.fillRect(0, 0, tract.width, tract.height);
    g.lineWidth = 0.6; g.strokeStyle = "#8a5a50"; g.fillStyle = "#f4d9d0";
    for (const q of D.quads) {
      g.beginPath();
      q.forEach((k, i) => (i ? g.lineTo : g.moveTo).call(g, m.X(n[2 * k]), m.Y(n[2 * k + 1])));
      g.closePath(); g.fill(); g.stroke();
    }
    g.lineWidth = 2.5; g.strokeStyle = "#c0392b"; g.beginPath();
    D.surface.forEach((k, i) => (i ? g.lineTo : g.moveTo).call(g, m.X(n[2 * k]), m.Y(n[2 * k + 1])));
    g.stroke();
    g.lineWidth = 2.5; g.strokeStyle = "#1f3a93";
    for (const w of D.walls) {
      g.beginPath();
      w.forEach((p, i) => (i ? g.lineTo : g.moveTo).call(g, m.X(p[0]), m.Y(p[1])));
      g.stroke();
    }
    g.fillStyle = "#000"; g.fillRect(20, tract.height - 16, 10 * m.s, 3);  // 10-mm scale bar
    g.font = "12px sans-serif"; g.fillText("10 mm", 20, tract.height - 20);
    g.fillText("tongue (mesh, surface) and walls, mm", 20, 18);
  }
  function drawArea(t) {
    const g = area.getContext("2d"), [a, b, u] = framesAt(t), fr = u < 0.5 ? D.areas[a] : D.areas[b];
    const L = 44, B = area.height - 34, W = area.width - L - 12, H = B - 24;
    const X = (d) => L + (d / D.max_length_cm) * W, Y = (v) => B - (v / D.max_area_cm2) * H;
    g.fillStyle = "#fff"; g.fillRect(0, 0, area.width, area.height);
    g.strokeStyle = "#000"; g.lineWidth = 1; g.strokeRect(L, B - H, W, H);
    g.fillStyle = "#000"; g.font = "11px sans-serif";
    for (let d = 0; d <= D.max_length_cm; d += 2) g.fillText(d.toFixed(0), X(d) - 4, B + 13);
    for (let v = 0; v <= D.max_area_cm2; v += 2) g.fillText(v.toFixed(0), L - 16, Y(v) + 4);
    g.fillText("distance from the glottis (cm)", L + W / 2 - 80, B + 28);
    g.fillText("area (cm²)", 4, 16);
    g.fillStyle = "#2a9d8f"; g.beginPath(); g.moveTo(X(0), Y(0));
    let d = 0;
    fr.l.forEach((len, i) => { g.lineTo(X(d), Y(fr.a[i])); d += len; g.lineTo(X(d), Y(fr.a[i])); });
    g.lineTo(X(d), Y(0)); g.closePath(); g.fill();
  }
  function drawSpec(t) {
    const g = spec.getContext("2d"), s = D.spectrogram;
    const L = 54, T = 10, W = spec.width - L - 10, H = spec.height - 70;
    const X = (x) => L + ((x - s.t0) / (s.t1 - s.t0)) * W, Y = (f) => T + H - (f / s.f_max) * H;
    g.fillStyle = "#fff"; g.fillRect(0, 0, spec.width, spec.height);
    if (specImage.complete) g.drawImage(specImage, L, T, W, H);
    g.save(); g.beginPath(); g.rect(L, T, W, H); g.clip();  // the formants within the plot only
    g.fillStyle = "#d62728";
    D.formants.f.forEach((fs, k) => fs.forEach((f) => g.fillRect(X(D.formants.t[k]) - 1, Y(f) - 1, 2, 2)));
    g.restore();
    g.strokeStyle = "#000"; g.lineWidth = 1; g.strokeRect(L, T, W, H);
    g.fillStyle = "#000"; g.font = "11px sans-serif";
    for (let f = 0; f <= s.f_max; f += 1000) g.fillText(String(f), 8, Y(f) + 4);
    g.fillText("Hz", 8, T + H / 2 + 20);
    for (const seg of D.segments) {
      g.fillRect(X(seg.s), T + H, 1, 22);
      g.fillText(seg.l, (X(seg.s) + X(seg.e)) / 2 - 3, T + H + 16);
    }
    for (let x = 0; x <= s.t1 + 1e-9; x += 0.1) g.fillText(x.toFixed(1), X(x) - 8, T + H + 36);
    g.fillText("time (s)", L + W / 2 - 20, T + H + 52);
    g.strokeStyle = "#0a84ff"; g.lineWidth = 2; g.beginPath();
    g.moveTo(X(t), T); g.lineTo(X(t), T + H + 22); g.stroke();
  }
  function draw() {
    const t = audio.currentTime;
    drawTract(t); drawArea(t); drawSpec(t);
    scrub.value = t;
    clock.textContent = t.toFixed(3) + " / " + D.duration_s.toFixed(3) + " s";
    play.textContent = audio.paused ? "play" : "pause";
  }
  function loop() { draw(); if (!audio.paused) requestAnimationFrame(loop); }
  function toggle() { if (audio.paused) audio.play().catch(() => {}); else audio.pause(); }
  function seek(t) { audio.currentTime = Math.min(Math.max(t, 0), D.duration_s); }
  function setSpeed(r) {
    r = Math.min(Math.max(r, 0.1), 1);
    audio.playbackRate = r; speed.value = r; speedLabel.textContent = r.toFixed(1) + "×";
  }
  play.addEventListener("click", toggle);
  scrub.addEventListener("input", () => seek(parseFloat(scrub.value)));
  speed.addEventListener("input", () => setSpeed(parseFloat(speed.value)));
  audio.addEventListener("play", () => requestAnimationFrame(loop));
  for (const ev of ["pause", "seeked", "loadedmetadata", "ended"]) audio.addEventListener(ev, draw);
  specImage.addEventListener("load", draw);
  document.addEventListener("keydown", (e) => {
    const step = e.shiftKey ? 0.1 : D.frames.t[1] - D.frames.t[0];
    if (e.code === "Space") toggle();
    else if (e.key === "ArrowLeft") seek(audio.currentTime - step);
    else if (e.key === "ArrowRight") seek(audio.currentTime + step);
    else if (e.key === "ArrowUp") setSpeed(audio.playbackRate + 0.1);
    else if (e.key === "ArrowDown") setSpeed(audio.playbackRate - 0.1);
    else return;
    e.preventDefault();
  });
  setSpeed(1);
  draw();
})();
