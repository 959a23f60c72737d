// The drag benchmark (not a test): what a user feels while dragging a slider. Against the
// release build in dist/, 1440×1000, all panels open. For every slider: press its thumb, move
// the mouse across the track and back in two seconds with trusted input (CDP
// Input.dispatchMouseEvent, one move every 8 ms — an ordinary USB mouse — fired on a timer,
// not waiting for the page), release. Meanwhile the page records every animation frame's
// interval (requestAnimationFrame), the Event Timing API's input-to-next-paint durations and
// the long tasks. Reports per slider p50/p95/max frame interval, frames over 17 ms and 100 ms,
// event durations, and the longest task. Every slider is dragged RUNS times (3 by default), one
// round after another; the table gives each slider's worst round (a figure that holds on a good
// day only is not met). Writes target/bench/drag.json.
//
//   node tests/e2e/drag.mjs            (uses the existing dist/; MOVE_MS=16 for a slower mouse)
//   MODEL=half-car node tests/e2e/drag.mjs   (any model's page: half-car, control, seat; writes drag-MODEL.json)
//   QUERY='?model=exercise&…' node tests/e2e/drag.mjs   (any link, e.g. an exercise's from
//   `qcar exercise --json`; writes drag-query.json)
//   CPU=1.75 node tests/e2e/drag.mjs   (the renderer's CPU slowed 1.75×: a slower machine's stand-in)
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import os from 'node:os';
import { serveDist, launch, waitForDraws, current, ROOT } from './harness.mjs';

const MOVE_MS = Number(process.env.MOVE_MS ?? 8);
const RUNS = Number(process.env.RUNS ?? 3);
const DRAG_MS = Number(process.env.DRAG_MS ?? 2000);
const QUERY = process.env.QUERY;
const CPU = Number(process.env.CPU ?? 1);
const MODEL = process.env.MODEL && process.env.MODEL !== 'quarter-car' ? process.env.MODEL : null;
// Any page but the quarter car's own (whose benchmark also times its random-road run).
const HALF = Boolean(MODEL) || Boolean(QUERY);
const pct = (xs, p) => {
  if (xs.length === 0) return 0;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))];
};
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const server = await serveDist();
const { page, errors, close } = await launch({ width: 1440, height: 1000 });
const report = { date: new Date().toISOString(), move_ms: MOVE_MS, drag_ms: DRAG_MS, cpu_slowdown: CPU, sliders: {} };
try {
  if (QUERY) {
    await page.goto(`${server.url}${QUERY}`);
    await page.locator('canvas.chart').first().waitFor();
    // Pages whose panels defer off-screen work (the slots) say when they have caught up.
    if (await page.locator('.panel-slot[data-current]').count()) await current(page);
  } else if (HALF) {
    await page.goto(`${server.url}?model=${MODEL}`);
    await page.locator('canvas.chart').first().waitFor();
    await current(page);
  } else {
    await page.goto(`${server.url}?asym=1`);
    await waitForDraws(page, '#bump-tire-force');
    await waitForDraws(page, '#design-map');
    // Every panel has caught up with the page's start (off-screen ones at idle time).
    await current(page);
  }
  await sleep(1000);
  const cdp = await page.context().newCDPSession(page);
  // CPU=2: the renderer slowed down twice (Chromium's CPU throttling), a slower machine's stand-in
  // beside the calibration figure of this one.
  if (CPU > 1) await cdp.send('Emulation.setCPUThrottlingRate', { rate: CPU });
  // The page-side recorder: frame times, event timings and long tasks, from start() to stop().
  await page.evaluate(() => {
    const rec = { on: false, frames: [], events: [], long: [] };
    window.__rec = rec;
    const loop = (t) => { if (rec.on) rec.frames.push(t); requestAnimationFrame(loop); };
    requestAnimationFrame(loop);
    new PerformanceObserver((l) => { if (rec.on) for (const e of l.getEntries()) rec.events.push(e.duration); })
      .observe({ type: 'event', durationThreshold: 16, buffered: false });
    new PerformanceObserver((l) => { if (rec.on) for (const e of l.getEntries()) rec.long.push(e.duration); })
      .observe({ type: 'longtask', buffered: false });
  });
  // SLIDERS=id,id…: only those (a slider's own investigation).
  const only = process.env.SLIDERS?.split(',');
  const sliders = (await page.locator('.params input[type=range]').evaluateAll((els) => els.map((e) => e.id)))
    .filter((id) => !only || only.includes(id));
  report.rounds = [];
  for (let round = 0; round < RUNS; round++) {
  const results = {};
  for (const id of sliders) {
    const el = page.locator(`#${id}`);
    if (process.env.VERBOSE) console.error(`round ${round + 1}: ${id}`);
    // A slider an earlier drag hid (a value that turns a control off) is skipped, and said.
    if ((await el.count()) === 0) {
      results[id] = { absent: true };
      continue;
    }
    await el.scrollIntoViewIfNeeded();
    await sleep(300);
    const box = await el.boundingBox();
    if (!box) continue;
    const y = box.y + box.height / 2;
    const [x0, x1] = [box.x + 4, box.x + box.width - 4];
    // Start from the thumb's position.
    const start = await el.evaluate((e) => (Number(e.value) - Number(e.min)) / (Number(e.max) - Number(e.min)));
    const xs = x0 + start * (x1 - x0);
    await page.evaluate(() => { Object.assign(window.__rec, { on: true, frames: [], events: [], long: [] }); });
    await cdp.send('Input.dispatchMouseEvent', { type: 'mousePressed', x: xs, y, button: 'left', buttons: 1, clickCount: 1 });
    const n = Math.round(DRAG_MS / MOVE_MS);
    const sent = [];
    const t0 = Date.now();
    for (let i = 1; i <= n; i++) {
      // Across to the far end and back, as a hand would.
      const f = i / n;
      const x = f < 0.5 ? xs + (x1 - xs) * (2 * f) : x1 + (x0 - x1) * (2 * f - 1);
      sent.push(cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x, y, button: 'left', buttons: 1 }));
      const due = t0 + i * MOVE_MS;
      await sleep(Math.max(0, due - Date.now()));
    }
    await Promise.all(sent);
    await cdp.send('Input.dispatchMouseEvent', { type: 'mouseReleased', x: x0, y, button: 'left', buttons: 0, clickCount: 1 });
    await sleep(300);
    const rec = await page.evaluate(() => { window.__rec.on = false; return window.__rec; });
    const gaps = rec.frames.slice(1).map((t, i) => t - rec.frames[i]);
    results[id] = {
      frames: rec.frames.length,
      frame_p50_ms: +pct(gaps, 50).toFixed(1),
      frame_p95_ms: +pct(gaps, 95).toFixed(1),
      frame_max_ms: +Math.max(0, ...gaps).toFixed(1),
      frames_over_17_ms: gaps.filter((g) => g > 17.5).length,
      frames_over_100_ms: gaps.filter((g) => g > 100).length,
      event_p95_ms: +pct(rec.events, 95).toFixed(1),
      event_max_ms: +Math.max(0, ...rec.events).toFixed(1),
      longest_task_ms: +Math.max(0, ...rec.long).toFixed(1),
    };
  }
  report.rounds.push(results);
  }
  // Each slider's worst round.
  for (const id of sliders) {
    const rs = report.rounds.map((r) => r[id]).filter((r) => r && !r.absent);
    const hidden = report.rounds.filter((r) => r[id]?.absent).length;
    if (hidden) (report.absent ??= {})[id] = hidden;
    if (rs.length === 0) continue;
    const worst = (k) => Math.max(...rs.map((r) => r[k]));
    report.sliders[id] = {
      frames: Math.min(...rs.map((r) => r.frames)),
      frame_p50_ms: worst('frame_p50_ms'),
      frame_p95_ms: worst('frame_p95_ms'),
      frame_max_ms: worst('frame_max_ms'),
      frames_over_17_ms: worst('frames_over_17_ms'),
      frames_over_100_ms: worst('frames_over_100_ms'),
      event_p95_ms: worst('event_p95_ms'),
      event_max_ms: worst('event_max_ms'),
      longest_task_ms: worst('longest_task_ms'),
    };
  }
  // The random road's nonlinear run: the longest task while it runs.
  if (!HALF) {
  await page.locator('#random-panel').scrollIntoViewIfNeeded();
  await page.evaluate(() => { Object.assign(window.__rec, { on: true, frames: [], events: [], long: [] }); });
  await page.locator('#run-random').click();
  await page.locator('#random-time-domain').waitFor({ timeout: 60000 });
  await sleep(300);
  const run = await page.evaluate(() => { window.__rec.on = false; return window.__rec; });
  report.random_run_longest_task_ms = +Math.max(0, ...run.long).toFixed(1);
  }
  const all = Object.values(report.sliders);
  report.overall = {
    frame_p95_ms_worst: Math.max(...all.map((s) => s.frame_p95_ms)),
    frame_max_ms_worst: Math.max(...all.map((s) => s.frame_max_ms)),
    longest_task_ms: Math.max(...all.map((s) => s.longest_task_ms)),
  };
  report.machine = { cpus: os.cpus().length, model: os.cpus()[0]?.model, mem_gib: +(os.totalmem() / 2 ** 30).toFixed(1) };
  report.console_errors = errors;
  await mkdir(join(ROOT, 'target', 'bench'), { recursive: true });
  const file = QUERY ? 'drag-query.json' : MODEL ? `drag-${MODEL}.json` : 'drag.json';
  await writeFile(join(ROOT, 'target', 'bench', file), JSON.stringify(report, null, 2));
  console.log(`machine: ${report.machine.cpus} × ${report.machine.model}; a move every ${MOVE_MS} ms for ${DRAG_MS} ms; worst of ${RUNS} rounds`);
  console.log('slider                      frames  p50   p95   max  >17ms >100ms  event p95/max  longest task');
  for (const [id, s] of Object.entries(report.sliders)) {
    console.log(`${id.padEnd(28)}${String(s.frames).padStart(5)} ${String(s.frame_p50_ms).padStart(5)} ${String(s.frame_p95_ms).padStart(5)} ${String(s.frame_max_ms).padStart(5)} ${String(s.frames_over_17_ms).padStart(5)} ${String(s.frames_over_100_ms).padStart(5)}  ${s.event_p95_ms}/${s.event_max_ms}  ${s.longest_task_ms}`);
  }
  for (const [id, n] of Object.entries(report.absent ?? {})) console.log(`${id}: hidden by an earlier drag in ${n} of ${RUNS} rounds (not measured there)`);
  if (!HALF) console.log(`random-road run: longest task ${report.random_run_longest_task_ms} ms`);
  console.log(`(JSON: target/bench/${file})`);
} finally {
  await close();
  await server.close();
}
