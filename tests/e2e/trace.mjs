// Where a dragged frame goes (a benchmark tool, not a test): drags one slider as drag.mjs does
// (trusted input, a move every 8 ms for 2 s, the renderer's CPU slowed CPU× if asked) under a
// Chromium trace, and prints the renderer main thread's time by what it did (self time: the
// script's own work, style, layout, pre-paint, paint, commit, …), the compositor's and the
// raster threads' totals, and the slowest frames. Writes the raw trace to
// target/bench/trace-SLIDER.json (open it in chrome://tracing or Perfetto).
//
//   CPU=4 node tests/e2e/trace.mjs                       (the quarter car, its Ms slider)
//   CPU=4 MODEL=full-car SLIDER=param-b node tests/e2e/trace.mjs
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { serveDist, launch, current, ROOT } from './harness.mjs';

const CPU = Number(process.env.CPU ?? 1);
const MODEL = process.env.MODEL && process.env.MODEL !== 'quarter-car' ? process.env.MODEL : null;
const SLIDER = process.env.SLIDER ?? 'param-ms';
const MOVE_MS = Number(process.env.MOVE_MS ?? 8);
const DRAG_MS = Number(process.env.DRAG_MS ?? 2000);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const server = await serveDist();
const { page, close } = await launch({ width: 1440, height: 1000 });
try {
  await page.goto(`${server.url}${process.env.QUERY ?? (MODEL ? `?model=${MODEL}` : '')}`);
  await page.locator('canvas.chart').first().waitFor();
  await current(page);
  await sleep(1000);
  const cdp = await page.context().newCDPSession(page);
  if (CPU > 1) await cdp.send('Emulation.setCPUThrottlingRate', { rate: CPU });
  const el = page.locator(`#${SLIDER}`);
  await el.scrollIntoViewIfNeeded();
  await sleep(300);
  const box = await el.boundingBox();
  const y = box.y + box.height / 2;
  const [x0, x1] = [box.x + 4, box.x + box.width - 4];
  const start = await el.evaluate((e) => (Number(e.value) - Number(e.min)) / (Number(e.max) - Number(e.min)));
  const xs = x0 + start * (x1 - x0);

  const events = [];
  cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
  const done = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', {
    transferMode: 'ReportEvents',
    traceConfig: {
      includedCategories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink', 'cc', 'v8.execute', 'toplevel', 'benchmark'],
    },
  });
  await cdp.send('Input.dispatchMouseEvent', { type: 'mousePressed', x: xs, y, button: 'left', buttons: 1, clickCount: 1 });
  const n = Math.round(DRAG_MS / MOVE_MS);
  const t0 = Date.now();
  const sent = [];
  for (let i = 1; i <= n; i++) {
    const f = i / n;
    const x = f < 0.5 ? xs + (x1 - xs) * (2 * f) : x1 + (x0 - x1) * (2 * f - 1);
    sent.push(cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x, y, button: 'left', buttons: 1 }));
    await sleep(Math.max(0, t0 + i * MOVE_MS - Date.now()));
  }
  await Promise.all(sent);
  await cdp.send('Input.dispatchMouseEvent', { type: 'mouseReleased', x: x0, y, button: 'left', buttons: 0, clickCount: 1 });
  await sleep(300);
  await cdp.send('Tracing.end');
  await done;

  // Threads by name.
  const names = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  const mainKey = [...names].find(([, v]) => v === 'CrRendererMain')?.[0];
  // Self time by event name on one thread (complete events, nested by time).
  const selfTimes = (key) => {
    const xs = events
      .filter((e) => `${e.pid}:${e.tid}` === key && e.ph === 'X' && e.dur !== undefined)
      .sort((a, b) => a.ts - b.ts || b.dur - a.dur);
    const self = new Map();
    const stack = [];
    let busy = 0;
    for (const e of xs) {
      while (stack.length && stack[stack.length - 1].end <= e.ts) stack.pop();
      const parent = stack[stack.length - 1];
      if (parent) parent.child += e.dur;
      else busy += e.dur;
      const node = { e, end: e.ts + e.dur, child: 0 };
      stack.push(node);
      node.finish = () => self.set(e.name, (self.get(e.name) ?? 0) + e.dur - node.child);
      xs.__nodes = xs.__nodes ?? [];
      xs.__nodes.push(node);
    }
    for (const node of xs.__nodes ?? []) node.finish();
    return { self, busy };
  };
  const { self, busy } = selfTimes(mainKey);
  const rows = [...self].sort((a, b) => b[1] - a[1]).slice(0, 18);
  console.log(`slider ${SLIDER}${MODEL ? ` on ${MODEL}` : ''}, CPU ×${CPU}, ${DRAG_MS} ms drag: main thread busy ${(busy / 1000).toFixed(0)} ms`);
  for (const [name, us] of rows) console.log(`  ${name.padEnd(34)} ${(us / 1000).toFixed(1).padStart(8)} ms`);
  for (const [key, name] of names) {
    if (!/Compositor|Raster|CompositorTileWorker/.test(name)) continue;
    const { busy: b } = selfTimes(key);
    if (b > 0) console.log(`  thread ${name}: busy ${(b / 1000).toFixed(0)} ms`);
  }
  // The frames: each BeginMainFrame's length on the main thread.
  const frames = events
    .filter((e) => `${e.pid}:${e.tid}` === mainKey && e.name === 'ThreadProxy::BeginMainFrame' && e.dur)
    .map((e) => e.dur / 1000);
  frames.sort((a, b) => b - a);
  console.log(`  main frames: ${frames.length}, longest ${frames.slice(0, 6).map((f) => f.toFixed(1)).join(', ')} ms`);
  await mkdir(join(ROOT, 'target', 'bench'), { recursive: true });
  await writeFile(join(ROOT, 'target', 'bench', `trace-${SLIDER}.json`), JSON.stringify({ traceEvents: events }));
} finally {
  await close();
  await server.close();
}
