// Finding your way on a long page, and the page's accessibility: the panel index jumps to each
// panel and marks where you are; axe-core's WCAG 2.1 A/AA rules report no violation at a phone
// width and a desktop width, with the nonlinear elements on (two-stage damper, stops: more
// controls and notes), nor on an embedded panel. Screenshots: target/e2e-screenshots/index-*.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, screenshot, waitForDraws, current, axe } from './harness.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

const PANELS = ['equations', 'modes', 'frf', 'bump', 'random', 'real-road'];
const NONLINEAR = '?cr=900&knee=0.2&crh=300&cch=200&stop-gap-compression=0.05&stop-gap-rebound=0.08';

/** Jumps to `panel` through the index and waits for it to be computed and on screen. */
async function jump(page, panel) {
  await page.locator(`#panel-index a[data-panel="${panel}"]`).click();
  await current(page, panel);
  await page.waitForFunction(
    (id) => {
      const r = document.getElementById(id)?.getBoundingClientRect();
      return r && r.top >= 0 && r.top < window.innerHeight - 80;
    },
    `${panel}-panel`,
    { timeout: 10000 },
  ).catch(async (e) => {
    const r = await page.locator(`#${panel}-panel`).evaluate((el) => [el.getBoundingClientRect().top, window.scrollY, document.body.scrollHeight, location.hash, document.querySelector('#panel-index [aria-current]')?.dataset.panel, document.getElementById('panel-index').scrollLeft, [...document.querySelectorAll('.panel-slot, .params, .masthead, #model-switch')].map((e) => `${e.dataset.panel ?? e.className}:${Math.round(e.getBoundingClientRect().top + scrollY)}+${Math.round(e.getBoundingClientRect().height)}`).join(' ')]);
    throw new Error(`${panel}: top, scrollY, page height ${r}: ${e.message}`);
  });
}

for (const [width, height] of [[390, 844], [1440, 900]]) {
  test(`the index reaches every panel, and axe finds nothing, at ${width}px`, async () => {
    const { page, errors, close } = await launch({ width, height });
    try {
      await page.goto(`${server.url}${NONLINEAR}`);
      await waitForDraws(page, '#frf-chart');
      const nav = page.locator('nav#panel-index');
      assert.equal(await nav.getAttribute('aria-label'), 'Panels');
      // Every panel in one tap, in any order (last to first: the longest jumps first).
      for (const panel of [...PANELS].reverse()) {
        await jump(page, panel);
        await page.waitForFunction(
          (p) => document.querySelector('#panel-index a[aria-current="location"]')?.dataset.panel === p,
          panel,
          { timeout: 5000 },
        ).catch(async (e) => {
          const now = await page.locator('#panel-index a[aria-current="location"]').getAttribute('data-panel').catch(() => null);
          throw new Error(`${panel}: the index marks ${now}: ${e.message}`);
        });
        // Its heading is visible: not under the index, nor under the parameters' strip on a phone.
        const shown = await page.locator(`#${panel}-panel h2`).evaluate((h) => {
          const r = h.getBoundingClientRect();
          const at = document.elementFromPoint(r.left + 4, r.top + r.height / 2);
          return h.contains(at) || at === h;
        });
        assert.ok(shown, `${panel}: its heading is covered after the jump`);
      }
      await screenshot(page, `index-${width}`);
      // The keyboard reaches the index's links, and Enter follows one.
      await page.locator('#panel-index a[data-panel="modes"]').focus();
      await page.keyboard.press('Enter');
      await current(page, 'modes');
      // Every panel has been seen (and computed): axe reads the whole page.
      const violations = await axe(page);
      assert.deepEqual(violations, [], JSON.stringify(violations, null, 1));
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}

test('an embedded panel has no index and no axe violation', async () => {
  const { page, errors, close } = await launch({ width: 390, height: 844 });
  try {
    await page.goto(`${server.url}?embed=frf`);
    await waitForDraws(page, '#frf-chart');
    assert.equal(await page.locator('#panel-index').isVisible(), false, 'an embed shows its panel only');
    const violations = await axe(page);
    assert.deepEqual(violations, [], JSON.stringify(violations, null, 1));
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('printed pages leave the index out', async () => {
  const { page, close } = await launch({ width: 1440, height: 900 });
  try {
    await page.goto(server.url);
    await waitForDraws(page, '#frf-chart');
    await page.emulateMedia({ media: 'print' });
    assert.equal(await page.locator('#panel-index').isVisible(), false);
  } finally {
    await close();
  }
});

/** Waits until the address bar's `fold` value is `want` (null: no `fold` key). */
async function foldInUrl(page, want) {
  await page.waitForFunction((w) => new URLSearchParams(location.search).get('fold') === w, want, { timeout: 5000 })
    .catch(async (e) => { throw new Error(`fold in the URL is ${new URL(page.url()).searchParams.get('fold')}, not ${want}: ${e.message}`); });
}

test('a panel folds to its heading, stays folded in its link, and the index shows it again', async () => {
  const { page, errors, close } = await launch({ width: 390, height: 844 });
  try {
    await page.goto(`${server.url}?fold=bump`);
    await waitForDraws(page, '#frf-chart');
    const bump = page.locator('#bump-panel');
    assert.match(await bump.getAttribute('class'), /folded-panel/, 'the link folds the bump panel');
    assert.equal(await page.locator('#bump-panel canvas').count(), 0, 'folded: nothing drawn');
    const show = page.locator('#bump-panel [data-unfold]');
    assert.equal(await show.getAttribute('aria-expanded'), 'false');
    assert.equal(await show.getAttribute('aria-label'), 'Show Bump response');
    // Fold another from its own button: both in the link, in the page's order.
    const fold = page.locator('.panel-slot[data-panel="modes"] > .fold-panel');
    assert.equal(await fold.getAttribute('aria-expanded'), 'true');
    await fold.click();
    await page.locator('#modes-panel.folded-panel').waitFor();
    await foldInUrl(page, 'modes,bump');
    // A road slider moves: the folded bump panel stays a heading, drawing nothing.
    await page.locator('#param-height').fill('60');
    await page.waitForTimeout(800);
    assert.equal(await page.locator('#bump-panel canvas').count(), 0, 'still folded, nothing drawn');
    // axe with folded panels, and printing leaves them out.
    const violations = await axe(page);
    assert.deepEqual(violations, [], JSON.stringify(violations, null, 1));
    await page.emulateMedia({ media: 'print' });
    assert.equal(await page.locator('.panel-slot[data-panel="modes"]').isVisible(), false, 'a folded panel is not printed');
    assert.equal(await page.locator('.panel-slot[data-panel="frf"]').isVisible(), true);
    await page.emulateMedia({ media: 'screen' });
    // The link restores the folds.
    await page.goto(page.url());
    await page.locator('#modes-panel.folded-panel').waitFor();
    assert.match(await page.locator('#bump-panel').getAttribute('class'), /folded-panel/);
    // A jump from the index to a folded panel shows it, computed and on screen.
    await jump(page, 'bump');
    await waitForDraws(page, '#bump-tire-force');
    assert.doesNotMatch(await page.locator('#bump-panel').getAttribute('class'), /folded-panel/);
    await foldInUrl(page, 'modes');
    // A bad value is named, with the panels allowed.
    await page.goto(`${server.url}?fold=modes,wheels`);
    await page.locator('#modes-panel.folded-panel').waitFor();
    const notice = await page.locator('#notice').textContent();
    assert.match(notice, /fold: no panel wheels; allowed \(comma-separated\) equations, modes/);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

for (const [model, key, chart] of [['half-car', 'frf', '#hc-frf-chart'], ['control', 'tradeoff', '#tradeoff-panel canvas'], ['seat', 'design', '#seat-design-chart'], ['full-car', 'random', '#fc-coherence-chart']]) {
  test(`the ${model} page's panels fold too, in its link`, async () => {
    const { page, errors, close } = await launch({ width: 1440, height: 900 });
    try {
      await page.goto(`${server.url}?model=${model}&fold=${key}`);
      await page.locator(`#${key}-panel.folded-panel`).waitFor();
      assert.equal(await page.locator(chart).count(), 0, 'folded: not drawn');
      await page.locator(`#${key}-panel [data-unfold]`).click();
      await page.locator(chart).first().waitFor();
      await foldInUrl(page, null);
      await page.locator(`.panel-slot[data-panel="${key}"] > .fold-panel`).click();
      await page.locator(`#${key}-panel.folded-panel`).waitFor();
      await foldInUrl(page, key);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}
