// Browser benchmark (not part of the test suite): against the release build in dist/, with all
// panels laid out, drives every slider through 200 values and measures, per input event, the
// time from dispatching the input event to the end of the last render effect or chart redraw
// it caused (window.__qcarFrameDone, stamped by the app). Reports p50/p95/max per slider and
// overall, first contentful paint, and the wasm size; writes target/bench/browser.json.
//
//   ./scripts/bench.sh            (builds the release first)
//   node tests/e2e/bench.mjs      (uses the existing dist/)
import { mkdir, writeFile, readdir, readFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import os from 'node:os';
import { serveDist, launch, waitForDraws, ROOT, DIST } from './harness.mjs';

const N_VALUES = Number(process.env.BENCH_VALUES ?? 200);
const pct = (xs, p) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))];
};
const summary = (xs) => ({ n: xs.length, p50_ms: pct(xs, 50), p95_ms: pct(xs, 95), max_ms: Math.max(...xs) });

const server = await serveDist();
const { page, errors, close } = await launch({ width: 1440, height: 1000 });
try {
  await page.goto(server.url);
  await waitForDraws(page, '#bump-tire-force');
  const fcp = await page.evaluate(() => new Promise((resolve) => {
    new PerformanceObserver((list) => {
      const e = list.getEntriesByName('first-contentful-paint')[0];
      if (e) resolve(e.startTime);
    }).observe({ type: 'paint', buffered: true });
    setTimeout(() => resolve(null), 3000);
  }));
  const sliders = await page.locator('input[type=range]').evaluateAll((els) => els.map((e) => e.id));
  const results = {};
  const samples = [];
  const perChart = {};
  for (const id of sliders) {
    const times = await page.evaluate(async ([id, n]) => {
      const el = document.getElementById(id);
      const [min, max, step] = [+el.min, +el.max, +el.step];
      const tick = () => new Promise((r) => setTimeout(r, 0));
      const out = [];
      const draws = {};
      const canvases = [...document.querySelectorAll('canvas.chart')];
      const counts = () => canvases.map((c) => Number(c.dataset.draws));
      for (let i = 0; i < n; i++) {
        const before = counts();
        // Sweep up and back down so that every value differs from the last.
        const f = i < n / 2 ? (2 * i) / n : 2 - (2 * i) / n;
        const v = min + Math.round((f * (max - min)) / step) * step;
        el.value = String(v);
        const t0 = performance.now();
        window.__qcarFrameDone = 0;
        el.dispatchEvent(new InputEvent('input', { bubbles: true }));
        // Let every scheduled render and effect run; stop when nothing new has finished.
        let last = -1;
        for (let k = 0; k < 50; k++) {
          await tick();
          if (window.__qcarFrameDone === last) break;
          last = window.__qcarFrameDone;
        }
        if (last > 0) out.push(last - t0);
        counts().forEach((k, j) => {
          if (k > before[j]) (draws[canvases[j].id] ??= []).push(Number(canvases[j].dataset.drawMs));
        });
        await new Promise((r) => requestAnimationFrame(() => r()));
      }
      return { out, draws };
    }, [id, N_VALUES]);
    results[id] = summary(times.out);
    samples.push(...times.out);
    for (const [chart, ms] of Object.entries(times.draws)) (perChart[chart] ??= []).push(...ms);
  }
  const files = await readdir(DIST);
  const wasm = files.find((f) => f.endsWith('.wasm'));
  const bytes = await readFile(join(DIST, wasm));
  const report = {
    date: new Date().toISOString(),
    machine: { cpus: os.cpus().length, model: os.cpus()[0]?.model, mem_gib: +(os.totalmem() / 2 ** 30).toFixed(1) },
    browser: await page.evaluate(() => navigator.userAgent),
    values_per_slider: N_VALUES,
    first_contentful_paint_ms: fcp,
    wasm_bytes: bytes.length,
    wasm_gzip_bytes: gzipSync(bytes, { level: 9 }).length,
    overall: summary(samples),
    per_slider: results,
    per_chart_draw: Object.fromEntries(Object.entries(perChart).map(([k, v]) => [k, summary(v)])),
    console_errors: errors,
  };
  await mkdir(join(ROOT, 'target', 'bench'), { recursive: true });
  await writeFile(join(ROOT, 'target', 'bench', 'browser.json'), JSON.stringify(report, null, 2));
  console.log(`machine: ${report.machine.cpus} × ${report.machine.model}, ${report.machine.mem_gib} GiB`);
  console.log(`first contentful paint: ${fcp?.toFixed(1)} ms; wasm ${report.wasm_bytes} B, ${report.wasm_gzip_bytes} B gzip`);
  console.log('slider            n    p50 ms   p95 ms   max ms');
  for (const [id, r] of Object.entries(results)) {
    console.log(`${id.padEnd(16)} ${String(r.n).padStart(4)} ${r.p50_ms.toFixed(2).padStart(8)} ${r.p95_ms.toFixed(2).padStart(8)} ${r.max_ms.toFixed(2).padStart(8)}`);
  }
  const o = report.overall;
  console.log(`${'overall'.padEnd(16)} ${String(o.n).padStart(4)} ${o.p50_ms.toFixed(2).padStart(8)} ${o.p95_ms.toFixed(2).padStart(8)} ${o.max_ms.toFixed(2).padStart(8)}`);
  console.log('\nchart draw time (one canvas, one redraw)');
  console.log('chart             n    p50 ms   p95 ms   max ms');
  for (const [id, r] of Object.entries(report.per_chart_draw)) {
    console.log(`${id.padEnd(16)} ${String(r.n).padStart(5)} ${r.p50_ms.toFixed(2).padStart(8)} ${r.p95_ms.toFixed(2).padStart(8)} ${r.max_ms.toFixed(2).padStart(8)}`);
  }
  console.log('(JSON: target/bench/browser.json)');
  if (errors.length) { console.error(errors); process.exitCode = 1; }
} finally {
  await close();
  await server.close();
}
