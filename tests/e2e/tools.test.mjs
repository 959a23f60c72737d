// Every page has every tool (crates/web/src/page/: one shell, one chrome): on the quarter car's,
// the half car's, the control page, the seat's and the full car's: Pin as baseline and Clear it, Reset, Copy link saying it
// copied (the link writes every value and opens the same page), Print with the values on the
// handout, the embed code whose embed opens with "Open in Quarter-Car Lab", and the frequency
// response's PNG, SVG, CSV and JSON.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, waitForDraws } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const PAGES = [
  { query: '', frf: '#frf-chart', bar: '#frf-export', slider: 'ks', value: '23000', printed: /Spring rate Ks = 23000 N\/m/ },
  { query: 'model=half-car', frf: '#hc-frf-chart', bar: '#hc-frf-export', slider: 'ks-front', value: '23000', printed: /Spring rate, front Ksf = 23000 N\/m/ },
  { query: 'model=control', frf: '#control-frf-chart', bar: '#control-frf-export', slider: 'ks', value: '23000', printed: /Spring rate Ks = 23000 N\/m/ },
  { query: 'model=seat', frf: '#seat-frf-chart', bar: '#seat-frf-export', slider: 'seat-ks', value: '23000', printed: /Seat spring k_seat = 23000 N\/m/ },
  { query: 'model=full-car', frf: '#fc-frf-chart', bar: '#fc-frf-export', slider: 'arb-front', value: '23000', printed: /Front anti-roll bar k_arb,f = 23000 N·m\/rad/ },
];

for (const p of PAGES) {
  test(`every tool on ${p.query || 'the quarter car'}`, async () => {
    const { page, errors, close } = await launch({ width: 1440, height: 900 });
    try {
      await page.goto(`${server.url}?${p.query}`);
      await waitForDraws(page, p.frf);
      const box = page.locator(`.param-number[data-key="${p.slider}"]`);
      await box.fill(p.value);
      await box.press('Enter');
      // Pin, then clear.
      await page.locator('#pin').click();
      await page.locator('#baseline-note').waitFor();
      await page.locator('#unpin').click();
      await page.locator('#pin').waitFor();
      // Copy link: said, shown, and it opens the same values.
      assert.equal(await page.locator('#link-copied').innerText(), '');
      await page.locator('#copy-link').click();
      await page.waitForFunction(() => document.querySelector('#link-copied')?.innerText === 'Link copied');
      const link = await page.locator('#permalink').inputValue();
      assert.ok(new URL(link).searchParams.get(p.slider) === p.value, link);
      // Every value is written, not only what differs from the defaults.
      assert.ok(new URL(link).searchParams.has('speed'), `the speed in ${link}`);
      // Print: the handout's values.
      assert.equal(await page.locator('#print').count(), 1);
      await page.emulateMedia({ media: 'print' });
      assert.match(await page.locator('#print-summary').innerText(), p.printed);
      await page.emulateMedia({ media: 'screen' });
      // The frequency response's downloads.
      const labels = await page.locator(`${p.bar} button`).evaluateAll((bs) => bs.map((b) => b.dataset.export));
      assert.deepEqual(labels, ['PNG', 'SVG', 'CSV', 'JSON'], p.bar);
      // The embed code, and its embed's way back to the whole page.
      await page.locator('#embed-code summary').click();
      await page.locator('#copy-embed').click();
      const code = await page.locator('#embed-snippet').inputValue();
      const src = code.match(/src="([^"]+)"/)[1].replaceAll('&amp;', '&');
      assert.match(src, /embed=frf/);
      await page.goto(src);
      await waitForDraws(page, p.frf);
      const full = await page.locator('.open-full a').getAttribute('href');
      assert.ok(!new URL(full).searchParams.has('embed') && new URL(full).searchParams.get(p.slider) === p.value, full);
      // Reset: the defaults back (on the whole page).
      await page.goto(link);
      await waitForDraws(page, p.frf);
      await page.locator('#reset').click();
      await page.waitForFunction((k) => document.querySelector(`.param-number[data-key="${k}"]`).value !== '23000', p.slider);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}
