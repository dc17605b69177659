// End-to-end test of the dashboard in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core from web/node_modules): starts `twinmix serve` on a free loopback port with a
// fresh database, loads the dashboard, submits a tiny kneading study through its form, and
// checks that the run's progress bar moves and that its <M>(t) curves appear in both charts; opens
// the run's page and checks its cross-section picture; submits a two-resolution ladder and checks
// that its page shows the convergence table and chart; then submits a study of 10 000 runs,
// cancels it, and checks that its page opens in under a second on its first page of runs, pages
// on, and that it shows as cancelled with its real progress (issue 22).
//
// usage: node tests/e2e/dashboard.mjs TWINMIX_BINARY SOURCE_DIR
// With TWINMIX_SCREENSHOTS=DIR it saves the pages it checks there (docs/api.md shows them).
// Exits 77 (CTest: skipped) when chromium or playwright-core is missing, saying which.
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import path from 'node:path';

const SKIP = 77;
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const TIMEOUT_MS = 180000;
const [twinmix, sourceDir] = process.argv.slice(2);
if (!twinmix || !sourceDir) {
  console.error('usage: node dashboard.mjs TWINMIX_BINARY SOURCE_DIR');
  process.exit(2);
}
if (!existsSync(CHROMIUM)) {
  console.log(`SKIPPED: ${CHROMIUM} is missing (bash scripts/setup.sh installs Debian's chromium)`);
  process.exit(SKIP);
}
let chromium;
try {
  chromium = createRequire(path.join(sourceDir, 'web', 'package.json'))('playwright-core').chromium;
} catch (e) {
  console.log(`SKIPPED: playwright-core is not installed in web/node_modules (bash scripts/setup.sh): ${e.message}`);
  process.exit(SKIP);
}

const study = {
  name: 'e2e-kneading',
  description: 'a coarse kneading block for the end-to-end test',
  base: { geometry: { element: 'kneading' }, resolution: { dp_mm: 4.0 },
          // 8 s of flow: with the step of 2026-12-24 a 3 s run could end between two of the
          // bar's updates, and the test needs to see one in between.
          time: { end_s: 8.0, output_every_s: 0.1 },
          // dp 4 mm leaves the 1.5 mm clearances unresolved: the study tiers' bounds at such
          // resolutions (studies/*.json, docs/trends.md), so that the run computes to the end.
          stability: { max_density_deviation: 0.5, max_wall_penetration_dp: 100 } },
  axes: { 'geometry.stagger_deg': [60] },
};
// A resolution ladder of the same block: its page draws the service's convergence table.
const ladder = { ...study, name: 'e2e-ladder', description: 'two resolutions for the convergence chart',
  base: { ...study.base, time: { end_s: 0.3, output_every_s: 0.1 } }, axes: { 'resolution.dp_mm': [4.0, 5.0] } };

// 10 000 channel runs (cheap to expand and estimate), cancelled before they run.
const huge = { name: 'e2e-huge', description: '10 000 points for the paging check',
  base: { geometry: { element: 'channel' }, resolution: { dp_mm: 0.5 }, time: { end_s: 0.01 } },
  axes: { 'fluid.viscosity_pa_s': Array.from({ length: 10000 }, (_, i) => 0.001 + i * 1e-6) } };
const SCREENSHOTS = process.env.TWINMIX_SCREENSHOTS || '';
async function screenshot(page, name) {
  if (SCREENSHOTS) await page.screenshot({ path: path.join(SCREENSHOTS, name) });  // the viewport
}

const work = mkdtempSync(path.join(tmpdir(), 'twinmix-e2e-'));
const server = spawn(twinmix, ['serve', '--db', path.join(work, 'e2e.db'), '--port', '0', '--workers', '1',
                               '--web', path.join(sourceDir, 'web')], { stdio: ['ignore', 'pipe', 'pipe'] });
let serverLog = '';
server.stderr.on('data', (d) => { serverLog += d; });
let browser;

function fail(message) {
  console.error(`FAILED: ${message}\n--- twinmix serve stderr ---\n${serverLog}`);
  process.exitCode = 1;
}

async function cleanup() {
  if (browser) await browser.close().catch(() => {});
  server.kill('SIGTERM');
  await new Promise((resolve) => { if (server.exitCode !== null) resolve(); else server.on('exit', resolve); });
  rmSync(work, { recursive: true, force: true });
}

const timer = setTimeout(() => { fail(`timed out after ${TIMEOUT_MS / 1000} s`); cleanup().then(() => process.exit(1)); }, TIMEOUT_MS);

try {
  const url = await new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/(http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve(m[1]);
    });
    server.on('exit', (code) => reject(new Error(`twinmix serve exited with ${code}`)));
  });
  const started = Date.now();
  // A fresh profile in the test's own folder (playwright passes it as --user-data-dir).
  browser = await chromium.launchPersistentContext(path.join(work, 'chromium-profile'), {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const page = await browser.newPage();
  await page.setViewportSize({ width: 1200, height: 900 });
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  // A request that fails counts, but not one the browser itself aborted because the test moved
  // the page on (page.goto while a poll or a curve fetch was in flight: net::ERR_ABORTED); a
  // dropped or refused connection reads otherwise (net::ERR_CONNECTION_RESET, ERR_EMPTY_RESPONSE).
  page.on('requestfailed', (r) => {
    const why = (r.failure() && r.failure().errorText) || '';
    if (!r.url().includes('/api/events') && why !== 'net::ERR_ABORTED') pageErrors.push(`request failed: ${r.url()} (${why})`);
  });
  await page.goto(url);
  await page.waitForSelector('#spec');
  if (!(await page.evaluate(() => typeof window.uPlot === 'function'))) throw new Error('uPlot did not load from /vendor/');
  await page.fill('#spec', JSON.stringify(study));
  await page.click('#submit');
  await page.waitForFunction(() => location.hash.startsWith('#/study/'), null, { timeout: 10000 });
  await page.waitForSelector('.bar[data-run]', { timeout: 10000 });

  // Sample the run's progress bar until the run is done; it must show values between 0 and 1.
  const seen = new Set();
  for (;;) {
    const { progress, status } = await page.evaluate(() => {
      const bar = document.querySelector('.bar[data-run]');
      const row = bar && bar.closest('tr');
      return { progress: bar ? Number(bar.dataset.progress) : NaN, status: row ? row.dataset.status : '' };
    });
    if (!Number.isNaN(progress)) seen.add(progress);
    if (['completed', 'unstable', 'failed', 'cancelled'].includes(status)) {
      if (status !== 'completed') throw new Error(`the run ended ${status}`);
      break;
    }
    await page.waitForTimeout(100);
  }
  const intermediate = [...seen].filter((v) => v > 0 && v < 1);
  console.log(`progress values seen: ${[...seen].sort().join(', ')}`);
  if (intermediate.length === 0) throw new Error('the progress bar never showed a value between 0 and 1');
  if (!seen.has(1)) {
    await page.waitForFunction(() => Number(document.querySelector('.bar[data-run]').dataset.progress) === 1, null, { timeout: 10000 });
  }
  // Both <M>(t) charts draw the run's curve.
  await page.waitForFunction(() => ['chart-one', 'chart-two'].every((id) => {
    const el = document.getElementById(id);
    return el && el.dataset.series === '1' && el.querySelector('canvas');
  }), null, { timeout: 15000 });
  const legend = await page.textContent('#chart-one');
  if (!legend.includes('stagger_deg=60')) throw new Error(`the legend does not name the parameter: ${legend}`);
  await screenshot(page, 'dashboard-study.png');
  // The run's page: its cross-section picture (the SVG of `twinmix geometry --svg`), its scene
  // and its error indicators.
  await page.click('#runs a[href^="#/run/"]');
  await page.waitForFunction(() => {
    const img = document.getElementById('run-section');
    return img && img.complete && img.naturalWidth > 0 && document.querySelectorAll('#run-scene tr').length > 0 &&
      document.querySelector('#run-indicators table');
  }, null, { timeout: 10000 });
  const sceneTable = await page.textContent('#run-scene');
  if (!sceneTable.includes('kneading')) throw new Error(`the run page does not show its element: ${sceneTable}`);
  const svg = await page.evaluate(async () => (await fetch(document.getElementById('run-section').src)).text());
  if (!svg.includes('<svg') || !svg.includes('kneading')) throw new Error(`the cross-section is not the kneading block's: ${svg.slice(0, 200)}`);
  await screenshot(page, 'dashboard-run.png');
  // A resolution ladder: its page shows the convergence table and chart once both runs end.
  await page.goto(url);
  await page.waitForSelector('#spec');
  await page.fill('#spec', JSON.stringify(ladder));
  await page.click('#submit');
  await page.waitForFunction(() => location.hash.startsWith('#/study/') && document.querySelector('.bar[data-run]'), null, { timeout: 10000 });
  await page.waitForFunction(() => {
    const section = document.getElementById('convergence-section');
    const chart = document.getElementById('chart-convergence');
    return section && !section.hidden && document.querySelectorAll('#convergence-table tbody tr').length === 2 &&
      chart.dataset.series === '1' && chart.querySelector('canvas');
  }, null, { timeout: 60000 });
  const convergence = await page.textContent('#convergence-table');
  if (!convergence.includes('completed')) throw new Error(`the convergence table shows no completed run: ${convergence}`);
  // 10 000 runs, cancelled at once: the study page opens on its first 200 runs in under a
  // second, pages on, and the study shows as cancelled with its real progress, not a full bar.
  const hugeId = await page.evaluate(async (spec) => {
    const post = await fetch('/api/studies?allow_large=true', { method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ study: spec }) });
    const body = await post.json();
    if (post.status !== 201) throw new Error(`submitting 10 000 runs: ${post.status} ${JSON.stringify(body).slice(0, 300)}`);
    const cancel = await fetch(`/api/studies/${body.study_id}/cancel`, { method: 'POST' });
    if (cancel.status !== 200) throw new Error(`cancel: ${cancel.status}`);
    return body.study_id;
  }, huge);
  await page.goto(`${url}#/`);
  await page.waitForFunction((id) => {
    const row = document.querySelector(`tr[data-study="${id}"]`);
    return row && row.querySelector('.state').textContent === 'cancelled';
  }, hugeId, { timeout: 15000 });
  const listed = await page.evaluate(async (id) => {
    const row = document.querySelector(`tr[data-study="${id}"]`);
    const api = await (await fetch(`/api/studies/${id}`)).json();
    return { first: document.querySelector('#studies tr').dataset.study, progress: Number(row.querySelector('.bar').dataset.progress),
             api: api.progress, completed: api.counts.completed, total: api.counts.total };
  }, hugeId);
  if (listed.first !== hugeId) throw new Error('the latest study is not listed first');
  // Its real progress: the runs that finished before the cancel (a few channel runs of 0.01 s
  // may), not the full bar a cancelled study used to show.
  console.log(`cancelled study: ${listed.completed} of ${listed.total} runs completed, bar at ${listed.progress}`);
  if (!(listed.progress < 0.5) || Math.abs(listed.progress - listed.api) > 1e-4)
    throw new Error(`the cancelled study's bar shows ${listed.progress}, its progress is ${listed.api}`);
  await screenshot(page, 'dashboard-studies.png');
  const openMs = await page.evaluate(async (id) => {
    const start = performance.now();
    location.hash = `#/study/${id}`;
    for (;;) {
      const rows = document.querySelectorAll('#runs tr').length;
      if (rows === 200) return performance.now() - start;
      if (performance.now() - start > 10000) throw new Error(`after 10 s the page shows ${rows} runs`);
      await new Promise((resolve) => setTimeout(resolve, 5));
    }
  }, hugeId);
  console.log(`a 10 000-run study opened on its first 200 runs in ${openMs.toFixed(0)} ms`);
  if (openMs > 1000) throw new Error(`the 10 000-run study took ${openMs.toFixed(0)} ms to open (limit 1000 ms)`);
  const pagerText = await page.textContent('#runs-pager');
  if (!pagerText.includes('1-200 of 10000')) throw new Error(`the pager reads ${pagerText}`);
  await page.click('#runs-pager button:has-text("next")');
  await page.waitForFunction(() => document.getElementById('runs-pager').textContent.includes('201-400 of 10000') &&
    document.querySelector('#runs tr td.num').textContent === '200', null, { timeout: 10000 });
  const studyState = await page.evaluate(() => document.querySelector('.state').textContent);
  if (studyState !== 'cancelled') throw new Error(`the study page shows ${studyState}`);
  await screenshot(page, 'dashboard-paging.png');
  if (pageErrors.length) throw new Error(`errors in the page: ${pageErrors.join('; ')}`);
  console.log(`PASSED in ${((Date.now() - started) / 1000).toFixed(1)} s (browser start to curves)`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  clearTimeout(timer);
  await cleanup();
}
