// The cold-start benchmark (not a test): from navigation to the first chart drawn, with a
// fresh profile (no cache), as a student opening a link does. Twice: unthrottled, and on a
// throttled phone profile (CPU 4× slower, 1.6 Mbit/s down, 750 kbit/s up, 150 ms round trip)
// from a host that serves the precompressed files (dist/*.gz, *.br). Where the time goes:
// the wasm's download (resource timing), its compile and instantiation up to the app's start
// (`qcar:start`), the first render (`qcar:first-render`), and each chart's first draw
// (`data-draws` watched from the first script on). Three runs each; writes
// target/bench/coldstart.json.
//
//   node tests/e2e/coldstart.mjs [query]     (uses the existing dist/; '?model=half-car' for the
//                                            half car, written to coldstart-half-car.json)
//   CPU=1.75 node tests/e2e/coldstart.mjs   (the unthrottled runs' CPU slowed 1.75×)
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import os from 'node:os';
import { serveDist, launch, ROOT } from './harness.mjs';

const RUNS = Number(process.env.RUNS ?? 3);
const CPU = Number(process.env.CPU ?? 1);
const query = process.argv[2] ?? '';
const server = await serveDist();
const report = { date: new Date().toISOString(), query, cpu_slowdown: CPU, machine: `${os.cpus().length} × ${os.cpus()[0]?.model}`, runs: [] };

async function once(throttled) {
  const { page, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.context().addInitScript(() => {
      window.__firstDraws = {};
      new MutationObserver((records) => {
        for (const r of records) {
          const el = r.target;
          if (el.tagName === 'CANVAS' && el.dataset.draws && !(el.id in window.__firstDraws)) {
            window.__firstDraws[el.id] = performance.now();
          }
        }
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-draws'] });
    });
    const cdp = await page.context().newCDPSession(page);
    // CPU=1.75: the "fast" profile's renderer slowed 1.75× (a slower machine's stand-in).
    if (!throttled && CPU > 1) await cdp.send('Emulation.setCPUThrottlingRate', { rate: CPU });
    if (throttled) {
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', {
        offline: false, latency: 150, downloadThroughput: (1.6e6 / 8), uploadThroughput: (750e3 / 8),
      });
    }
    await page.goto(`${server.url}${query}`);
    await page.waitForFunction(() => Object.keys(window.__firstDraws).length >= 1, null, { timeout: 60000 });
    await page.waitForTimeout(throttled ? 4000 : 1500);
    const t = await page.evaluate(() => {
      const mark = (n) => performance.getEntriesByName(n)[0]?.startTime ?? null;
      const wasm = performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.wasm') && !e.name.includes('worker'));
      const bytes = performance.getEntriesByType('resource').reduce((s, e) => s + (e.transferSize || 0), 0)
        + (performance.getEntriesByType('navigation')[0]?.transferSize ?? 0);
      const draws = Object.entries(window.__firstDraws).sort((a, b) => a[1] - b[1]);
      return {
        html_ms: performance.getEntriesByType('navigation')[0]?.responseEnd ?? null,
        wasm_arrived_ms: wasm[0]?.responseEnd ?? null,
        wasm_bytes: wasm[0]?.transferSize ?? null,
        start_ms: mark('qcar:start'),
        first_render_ms: mark('qcar:first-render'),
        first_chart_ms: draws[0]?.[1] ?? null,
        first_chart: draws[0]?.[0] ?? null,
        charts: Object.fromEntries(draws.map(([id, ms]) => [id, Math.round(ms)])),
        transferred_bytes: bytes,
      };
    });
    return t;
  } finally {
    await close();
  }
}

const f = (x) => (x == null ? '   –' : String(Math.round(x)).padStart(5));
console.log(`machine: ${report.machine}; ${RUNS} runs each, fresh profile`);
console.log('profile      html  wasm  start render first-chart (which)       transferred');
for (const throttled of [false, true]) {
  for (let i = 0; i < RUNS; i++) {
    const t = await once(throttled);
    report.runs.push({ throttled, ...t });
    if (process.env.DETAIL) console.log(JSON.stringify(t));
    console.log(`${throttled ? 'throttled' : 'fast     '}  ${f(t.html_ms)} ${f(t.wasm_arrived_ms)} ${f(t.start_ms)} ${f(t.first_render_ms)}  ${f(t.first_chart_ms)} ${String(t.first_chart).padEnd(18)} ${Math.round(t.transferred_bytes / 1024)} KB`);
  }
}
await mkdir(join(ROOT, 'target', 'bench'), { recursive: true });
const model = new URLSearchParams(query.replace(/^\?/, '')).get('model');
const file = model ? `coldstart-${model}.json` : 'coldstart.json';
await writeFile(join(ROOT, 'target', 'bench', file), JSON.stringify(report, null, 2));
console.log(`(JSON: target/bench/${file})`);
await server.close();
