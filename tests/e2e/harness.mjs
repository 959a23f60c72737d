// Shared harness for the end-to-end tests: a static server over dist/ on 127.0.0.1 and a
// headless Debian Chromium driven by playwright-core. Never downloads a browser.
import { createServer } from 'node:http';
import { readFile, mkdir, mkdtemp, rm } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { join, extname, resolve, normalize } from 'node:path';
import { tmpdir } from 'node:os';
import { chromium } from 'playwright-core';

export const ROOT = resolve(import.meta.dirname, '..', '..');
export const DIST = join(ROOT, 'dist');
export const SHOTS = join(ROOT, 'target', 'e2e-screenshots');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
};

/**
 * Serves dist/ (or the folder `root`) on an ephemeral loopback port, at the server's root or under `prefix` (e.g.
 * '/qcar/', as a GitHub Pages project site or an LMS folder would); anything outside the
 * prefix is a 404, and every 404 is recorded in `missing`. Returns { url, close, missing }.
 */
export async function serveDist({ prefix = '/', compressed = true, root = DIST } = {}) {
  const missing = [];
  if (!existsSync(join(root, 'index.html'))) {
    throw new Error('dist/index.html is missing: build first (scripts/test.sh does: trunk build --release)');
  }
  const server = createServer(async (req, res) => {
    try {
      const full = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      if (!full.startsWith(prefix)) { missing.push(full); res.writeHead(404).end('not found'); return; }
      const path = '/' + full.slice(prefix.length);
      let file = normalize(join(root, path));
      if (!file.startsWith(root)) { res.writeHead(403).end(); return; }
      if (path.endsWith('/')) file = join(file, 'index.html');
      const type = TYPES[extname(file)] ?? 'application/octet-stream';
      // As a host that serves the precompressed files does (nginx gzip_static/brotli_static).
      const accepts = String(req.headers['accept-encoding'] ?? '');
      for (const [enc, ext] of [['br', '.br'], ['gzip', '.gz']]) {
        if (compressed && accepts.includes(enc) && existsSync(file + ext)) {
          const body = await readFile(file + ext);
          res.writeHead(200, { 'content-type': type, 'content-encoding': enc, vary: 'accept-encoding' });
          res.end(body);
          return;
        }
      }
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': type });
      res.end(body);
    } catch {
      missing.push(req.url);
      res.writeHead(404).end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}${prefix}`, close: () => new Promise((ok) => server.close(ok)), missing };
}

export const CHROMIUM_ARGS = [
  '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/**
 * Launches Chromium in a fresh profile. Every console error and page error is collected in
 * `errors`; tests assert it stays empty.
 */
export async function launch({ width = 1440, height = 900, touch = false } = {}) {
  const profile = await mkdtemp(join(tmpdir(), 'qcar-e2e-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width, height },
    deviceScaleFactor: 1,
    ...(touch ? { hasTouch: true, isMobile: true } : {}),
  });
  // Every long task (over 50 ms on the main thread) from the first script on.
  await context.addInitScript(() => {
    window.__longTasks = [];
    try {
      new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__longTasks.push({ start: e.startTime, ms: e.duration }); })
        .observe({ type: 'longtask', buffered: true });
    } catch (_) { /* not supported: nothing recorded */ }
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(`console.error: ${msg.text()}`); });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  const close = async () => { await context.close(); await rm(profile, { recursive: true, force: true }); };
  return { context, page, errors, close };
}

/** Saves a screenshot under target/e2e-screenshots/ and returns its path. */
export async function screenshot(page, name) {
  await mkdir(SHOTS, { recursive: true });
  const path = join(SHOTS, `${name}.png`);
  await page.screenshot({ path, fullPage: true });
  return path;
}

/**
 * Waits until every panel shows the latest state (or the named ones: 'bump', 'random', …). A
 * panel off screen takes a change once the sliders have rested (crates/web/src/slots.rs), so a
 * test that reads one waits for it.
 */
export async function current(page, ...panels) {
  await page.waitForFunction(
    (names) => {
      const slots = [...document.querySelectorAll('.panel-slot[data-current]')];
      const wanted = names.length ? slots.filter((s) => names.includes(s.dataset.panel)) : slots;
      return wanted.length > 0 && wanted.every((s) => s.dataset.current === 'true');
    },
    panels,
    { timeout: 20000 },
  );
}

/** Waits until the app has mounted and drawn the given canvas at least `n` times. */
export async function waitForDraws(page, selector, n = 1) {
  await page.waitForFunction(
    ([sel, k]) => Number(document.querySelector(sel)?.dataset.draws ?? 0) >= k,
    [selector, n],
    { timeout: 20000 },
  );
}

/** The long tasks since `since` ms (performance.now()), longest first. */
export async function longTasks(page, since = 0) {
  return page.evaluate((t) => (window.__longTasks ?? []).filter((e) => e.start >= t).sort((a, b) => b.ms - a.ms), since);
}

/** The page's clock, ms (to measure long tasks from a point of a flow on). */
export const pageNow = (page) => page.evaluate(() => performance.now());

/** axe-core's WCAG 2.1 A and AA rules on the page as it is; the violations, summarised. */
export async function axe(page) {
  await page.addScriptTag({ path: join(ROOT, 'node_modules', 'axe-core', 'axe.min.js') });
  return page.evaluate(async () => {
    const r = await window.axe.run(document, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
    });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
  });
}
