// The twinmix dashboard: the list of studies, a page per study (runs, <M>(t) curves, trends,
// error against run time for convergence studies) and a page per run (its cross-section,
// parameters, error indicators, provenance). Live through /api/events (server-sent events)
// with a slow poll as fallback. No build step and no CDN: uPlot is served from /vendor/.
'use strict';

const POLL_MS = 5000;       // fallback refresh when the event stream is down
const DEBOUNCE_MS = 250;    // coalesces bursts of events into one refresh
const CHART_HEIGHT = 320;
const PALETTE = ['#3a7bd5', '#d5543a', '#2b9a4a', '#9a3ad5', '#d5a13a', '#3ab8d5', '#7a7a7a',
                 '#d53a8f', '#5a3ad5', '#8fd53a'];

const view = document.getElementById('view');
const state = { route: null, timer: null, curves: new Map(), charts: [], token: localStorage.getItem('twinmix-token') || '',
  studiesOffset: 0, runsOffset: 0 };
// Pages of the lists (the service's ?limit=&offset=): a study of 10 000 runs opens one page.
const STUDIES_PER_PAGE = 100;
const RUNS_PER_PAGE = 200;

// "101-200 of 340" with previous and next buttons that set state[key] and refresh.
function pager(key, offset, shown, total, perPage) {
  if (!total || total <= perPage) return '';
  return `<span class="muted">${offset + 1}-${offset + shown} of ${total}</span>
    <button data-page="${key}" data-offset="${Math.max(0, offset - perPage)}" ${offset === 0 ? 'disabled' : ''}>previous</button>
    <button data-page="${key}" data-offset="${offset + perPage}" ${offset + shown >= total ? 'disabled' : ''}>next</button>`;
}

function wirePager(element) {
  element.querySelectorAll('button[data-page]').forEach((b) => b.addEventListener('click', () => {
    state[b.dataset.page] = Number(b.dataset.offset);
    refresh();
  }));
}

function esc(text) {
  return String(text ?? '').replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}

function fmt(x, digits = 3) {
  if (x === null || x === undefined || Number.isNaN(x)) return '';
  if (typeof x !== 'number') return String(x);
  return Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(2) : Number(x.toPrecision(digits)).toString();
}

function seconds(s) {
  if (s === null || s === undefined) return '';
  if (s < 60) return `${fmt(s, 3)} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
  return `${Math.floor(s / 3600)} h ${Math.round((s % 3600) / 60)} min`;
}

function bar(fraction, status, id) {
  const pct = Math.max(0, Math.min(1, fraction || 0)) * 100;
  return `<span class="bar ${esc(status)}" data-progress="${(fraction || 0).toFixed(4)}"${id ? ` data-run="${esc(id)}"` : ''}
    role="progressbar" aria-valuenow="${pct.toFixed(0)}" aria-valuemin="0" aria-valuemax="100"><span style="width:${pct.toFixed(1)}%"></span></span>
    <span class="muted">${pct.toFixed(0)}%</span>`;
}

async function api(path, options = {}) {
  const headers = Object.assign({}, options.headers || {});
  if (options.method && options.method !== 'GET' && state.token) headers.Authorization = `Bearer ${state.token}`;
  const res = await fetch(path, Object.assign({}, options, { headers }));
  const type = res.headers.get('Content-Type') || '';
  const body = type.includes('json') ? await res.json() : await res.text();
  return { status: res.status, body };
}

// A parameter's value as a reader wants it: numbers to 6 significant digits (0.0110909, not
// 0.011090909090909092), anything else as JSON.
function paramValue(v) {
  return typeof v === 'number' ? String(Number(v.toPrecision(6))) : JSON.stringify(v);
}

function paramText(parameters) {
  return Object.entries(parameters || {}).map(([k, v]) => `${k.split('.').pop()}=${paramValue(v)}`).join(' ');
}

// ---------------------------------------------------------------- studies list

const EXAMPLE = {
  name: 'kneading-stagger-tiny',
  description: 'two stagger angles of a coarse kneading block',
  base: { geometry: { element: 'kneading' }, resolution: { dp_mm: 4.0 },
          time: { end_s: 1.0, output_every_s: 0.1 }, stability: { max_density_deviation: 0.5 } },
  axes: { 'geometry.stagger_deg': [30, 60] },
};

async function renderStudies() {
  const { body } = await api(`/api/studies?limit=${STUDIES_PER_PAGE}&offset=${state.studiesOffset}`);
  if (state.route.name !== 'studies') return;
  const rows = (body.studies || []).map((s) => `
    <tr data-study="${esc(s.study_id)}">
      <td><a href="#/study/${esc(s.study_id)}">${esc(s.name)}</a><div class="muted">${esc(s.study_id)}</div></td>
      <td>${esc(s.tier || '—')}</td>
      <td><span class="state ${esc(s.state)}">${esc(s.state)}</span></td>
      <td>${bar(s.progress, s.state)}</td>
      <td class="num">${s.counts.completed}/${s.counts.total}${s.counts.failed + s.counts.unstable ? ` <span class="flag">(${s.counts.failed} failed, ${s.counts.unstable} unstable)</span>` : ''}</td>
      <td>${s.eta_s != null && s.state === 'running' ? seconds(s.eta_s) : ''}</td>
      <td class="muted">${esc(s.submitted_at)}</td>
    </tr>`).join('');
  let list = document.getElementById('studies');
  if (!list) {
    view.innerHTML = `
      <section><h2>Studies</h2><table><thead><tr><th>study</th><th>tier</th><th>state</th><th>progress</th>
        <th>runs done</th><th>ETA</th><th>submitted</th></tr></thead><tbody id="studies"></tbody></table>
        <p id="studies-pager"></p></section>
      <section><h2>Submit a study</h2>
        <p class="muted">A study file (docs/studies.md). The same study submitted again is the same study.</p>
        <textarea id="spec"></textarea>
        <p>tier <input id="tier" placeholder="(none)" size="10">
           token <input id="token" type="password" placeholder="(when the service needs one)" size="24">
           <button id="submit">Submit</button></p>
        <div id="submit-result" class="errors"></div></section>`;
    document.getElementById('spec').value = JSON.stringify(EXAMPLE, null, 2);
    document.getElementById('token').value = state.token;
    document.getElementById('submit').addEventListener('click', submitStudy);
    list = document.getElementById('studies');
  }
  list.innerHTML = rows || '<tr><td colspan="7" class="muted">no studies yet</td></tr>';
  const pages = document.getElementById('studies-pager');
  pages.innerHTML = pager('studiesOffset', state.studiesOffset, (body.studies || []).length, body.total, STUDIES_PER_PAGE);
  wirePager(pages);
}

async function submitStudy() {
  const out = document.getElementById('submit-result');
  state.token = document.getElementById('token').value;
  localStorage.setItem('twinmix-token', state.token);
  let study;
  try {
    study = JSON.parse(document.getElementById('spec').value);
  } catch (e) {
    out.textContent = `not JSON: ${e.message}`;
    return;
  }
  const { status, body } = await api('/api/studies', {
    method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ study, tier: document.getElementById('tier').value }),
  });
  if (status === 200 || status === 201) {
    location.hash = `#/study/${body.study_id}`;
    return;
  }
  const err = body.error || {};
  out.textContent = `${status}: ${err.message || ''}\n` +
    (err.details || []).map((d) => `${d.study_path || d.path || ''}${d.scene_path ? ` (scene ${d.scene_path})` : ''}: ${d.reason}`).join('\n');
}

// ---------------------------------------------------------------- one study

async function renderStudy(id) {
  const [statusRes, runsRes] = await Promise.all([api(`/api/studies/${encodeURIComponent(id)}`), api(`/api/studies/${encodeURIComponent(id)}/runs?limit=${RUNS_PER_PAGE}&offset=${state.runsOffset}`)]);
  if (state.route.name !== 'study' || state.route.id !== id) return;
  if (statusRes.status !== 200) {
    view.innerHTML = `<section><h2>No such study</h2><p>${esc(statusRes.body.error?.message)}</p><a href="#/">all studies</a></section>`;
    return;
  }
  const s = statusRes.body;
  const runs = runsRes.body.runs || [];
  const names = runsRes.body.parameter_names || [];
  if (!document.getElementById('runs')) {
    view.innerHTML = `
      <section id="study-head"></section>
      <section><h2>Runs</h2><table><thead id="runs-head"></thead><tbody id="runs"></tbody></table>
        <p id="runs-pager"></p></section>
      <section><h2>&lt;M&gt;(t)</h2><div class="charts"><div class="chart" id="chart-one"></div><div class="chart" id="chart-two"></div></div>
        <p class="muted" id="curves-note"></p></section>
      <section id="convergence-section" hidden><h2>Error against run time</h2><div class="chart" id="chart-convergence"></div>
        <p class="muted">Largest difference from the finest resolution's run over the samples, of &lt;M&gt;(t) and of its gain
          &lt;M&gt;(t) − &lt;M&gt;(0) (which leaves out how each resolution samples the initial interface), against each run's wall time
          (docs/trends.md, "Convergence").</p><table id="convergence-table"></table></section>
      <section><h2>Trends</h2><div id="trends" class="muted">…</div></section>`;
    state.curves.clear();
    state.trendsKey = null;
  }
  // The trends and the convergence table change only when a run ends.
  const ended = runs.filter((r) => !['queued', 'running'].includes(r.status)).map((r) => `${r.run_id}:${r.status}`).join(',');
  if (state.trendsKey !== ended) { state.trendsKey = ended; loadTrends(id); }
  document.getElementById('study-head').innerHTML = `
    <h2>${esc(s.name)} <span class="state ${esc(s.state)}">${esc(s.state)}</span></h2>
    <p class="muted">${esc(s.description)}</p>
    <p>${bar(s.progress, s.state)} ${s.counts.completed} of ${s.counts.total} completed, ${s.counts.running} running, ${s.counts.queued} queued
      ${s.counts.failed ? `, <span class="flag">${s.counts.failed} failed</span>` : ''}${s.counts.unstable ? `, <span class="flag">${s.counts.unstable} unstable</span>` : ''}
      ${s.eta_s != null && s.state === 'running' ? ` · ETA ${seconds(s.eta_s)}` : ''}</p>
    <p class="muted">id ${esc(s.study_id)} · tier ${esc(s.tier || '—')} · model ${esc(s.model_version)} · submitted ${esc(s.submitted_at)}
      ${s.state === 'running' || s.state === 'queued' ? ' · <button id="cancel">Cancel</button>' : ''} · <a href="#/">all studies</a></p>`;
  const cancel = document.getElementById('cancel');
  if (cancel) cancel.addEventListener('click', async () => { await api(`/api/studies/${encodeURIComponent(id)}/cancel`, { method: 'POST' }); refresh(); });

  document.getElementById('runs-head').innerHTML = `<tr><th>#</th>${names.map((n) => `<th>${esc(n)}</th>`).join('')}
    <th>status</th><th>progress</th><th>sim time</th><th>wall time</th><th>error indicators</th><th>run</th></tr>`;
  document.getElementById('runs').innerHTML = runs.map((r) => `
    <tr data-run="${esc(r.run_id)}" data-status="${esc(r.status)}">
      <td class="num">${r.point}</td>
      ${names.map((n) => `<td>${esc(paramValue(r.parameters[n]))}</td>`).join('')}
      <td><span class="state ${esc(r.status)}">${esc(r.status)}</span>${r.attempt > 1 ? ` <span class="muted">attempt ${r.attempt}</span>` : ''}</td>
      <td>${bar(r.progress, r.status, r.run_id)}</td>
      <td class="num">${r.sim_time_s != null ? `${fmt(r.sim_time_s)}/${fmt(r.end_time_s)} s` : ''}</td>
      <td class="num">${seconds(r.wall_seconds ?? r.elapsed_s)}</td>
      <td class="indicators" data-run="${esc(r.run_id)}">${r.error ? `<span class="flag" title="${esc(r.error)}">⚠ ${esc(r.error.slice(0, 80))}</span>` : ''}
        ${(r.warnings || []).length ? `<span class="flag" title="${esc(r.warnings.join('\n'))}">${r.warnings.length} warning(s)</span>` : ''}</td>
      <td><a href="#/run/${esc(r.run_id)}" class="muted">${esc(r.run_id.slice(0, 12))}</a></td>
    </tr>`).join('');
  const pages = document.getElementById('runs-pager');
  pages.innerHTML = pager('runsOffset', state.runsOffset, runs.length, runsRes.body.total, RUNS_PER_PAGE);
  wirePager(pages);
  await loadCurves(runs, names);
}

// Error indicators past what the paper promises or what a sound run has (docs/analysis.md,
// "Error indicators"): density beyond 1 %, fluid inside a solid, escaped, lost or non-finite.
function flagged(name, v) {
  if (typeof v !== 'number') return false;
  if (name === 'max_density_deviation' || name === 'final_density_deviation') return v > 0.01;
  return /inside_solid|escaped|lost|non_finite/.test(name) && v > 0;
}

// A small table of a run's error indicators, flagged values first.
function indicatorTable(indicators) {
  const rows = Object.entries(indicators).filter(([, v]) => typeof v === 'number');
  if (!rows.length) return '';
  rows.sort(([a, x], [b, y]) => Number(flagged(b, y)) - Number(flagged(a, x)));
  const n = rows.filter(([k, v]) => flagged(k, v)).length;
  return `<details class="indicators"><summary>${n ? `<span class="flag">${n} flagged</span>` : 'none flagged'} of ${rows.length}</summary>
    <table>${rows.map(([k, v]) => `<tr class="${flagged(k, v) ? 'flag' : ''}"><td>${esc(k.replace(/_/g, ' '))}</td><td class="num">${esc(fmt(v))}</td></tr>`).join('')}</table></details>`;
}

// Curves are fetched once per finished run and kept.
async function loadCurves(runs, names) {
  const done = runs.filter((r) => r.status === 'completed' || r.status === 'unstable');
  await Promise.all(done.filter((r) => !state.curves.has(r.run_id)).map(async (r) => {
    const { status, body } = await api(`/api/runs/${r.run_id}/curves`);
    if (status !== 200) return;
    const details = await api(`/api/runs/${r.run_id}`);
    state.curves.set(r.run_id, { curves: body, run: r, detail: details.body });
  }));
  for (const r of done) {
    const entry = state.curves.get(r.run_id);
    const cell = document.querySelector(`td.indicators[data-run="${r.run_id}"]`);
    if (entry && cell) {
      const ind = indicatorTable(entry.detail.error_indicators || {});
      if (ind) cell.insertAdjacentHTML('beforeend', ind);
    }
  }
  const entries = done.map((r) => state.curves.get(r.run_id)).filter((e) => e && e.curves.t_s && e.curves.t_s.length);
  const label = (e) => (names.length ? names.map((n) => `${n.split('.').pop()}=${paramValue(e.run.parameters[n])}`).join(' ') : `point ${e.run.point}`);
  drawCurves('chart-one', 'Volume One (cross-channel)', entries, 'volume_one', label);
  drawCurves('chart-two', 'Volume Two (axial)', entries, 'volume_two', label);
  document.getElementById('curves-note').textContent = entries.length
    ? `${entries.length} run(s) with curves`
    : (done.length ? 'the finished runs recorded no <M>(t) curves (analysis.mixing off?)' : 'curves appear as runs finish');
}

function drawCurves(elementId, title, entries, key, label) {
  const el = document.getElementById(elementId);
  const signature = `${key}:${entries.map((e) => e.run.run_id).join(',')}:${el.clientWidth}`;
  if (el.dataset.signature === signature) return;
  el.dataset.signature = signature;
  el.innerHTML = '';
  el.dataset.series = String(entries.length);
  if (!entries.length) return;
  // uPlot wants one shared, ascending x; the union of sample times, gaps where a run has none.
  const times = [...new Set(entries.flatMap((e) => e.curves.t_s))].sort((a, b) => a - b);
  const data = [times];
  for (const e of entries) {
    const at = new Map(e.curves.t_s.map((t, i) => [t, (e.curves[key] || [])[i]]));
    data.push(times.map((t) => (at.has(t) ? at.get(t) : null)));
  }
  const series = [{ label: 't (s)' }].concat(entries.map((e, i) => ({
    label: label(e), stroke: PALETTE[i % PALETTE.length], width: 2, spanGaps: true })));
  new uPlot({ title, width: Math.max(320, el.clientWidth || 600), height: CHART_HEIGHT, series,
    scales: { x: { time: false }, y: { range: [0, 1] } },
    axes: [{ label: 't (s)' }, { label: '<M>' }] }, data, el);
}

// The service's convergence table (orchestrator/trends/trends.h): one point per coarser resolution.
function drawConvergence(convergence) {
  const section = document.getElementById('convergence-section');
  const rows = (convergence && convergence.rows) || [];
  if (rows.length < 2) { section.hidden = true; return; }
  section.hidden = false;
  const KEYS = [['max_abs_diff_one', 'V1 <M>'], ['max_abs_diff_two', 'V2 <M>'],
    ['max_abs_gain_diff_one', 'V1 gain'], ['max_abs_gain_diff_two', 'V2 gain']];
  document.getElementById('convergence-table').innerHTML = `<thead><tr><th>dp (mm)</th><th>status</th><th>particles</th><th>wall time</th>${
    KEYS.map(([, label]) => `<th>${esc(label)}</th>`).join('')}</tr></thead><tbody>${
    rows.map((r) => `<tr><td class="num">${fmt(r.dp_mm)}</td><td>${esc(r.status)}</td><td class="num">${r.particles ?? ''}</td>
      <td class="num">${seconds(r.wall_seconds)}</td>${KEYS.map(([k]) => `<td class="num">${r[k] != null ? fmt(r[k]) : ''}</td>`).join('')}</tr>`).join('')}</tbody>`;
  // Log axes: the reference itself (difference 0) and runs without a difference are left out.
  const points = rows.filter((r) => r.dp_mm !== convergence.reference_dp_mm && r.wall_seconds > 0)
    .sort((a, b) => a.wall_seconds - b.wall_seconds);
  const el = document.getElementById('chart-convergence');
  const signature = JSON.stringify(points);
  if (el.dataset.signature === signature) return;
  el.dataset.signature = signature;
  el.innerHTML = '';
  el.dataset.series = String(points.length);
  if (!points.length) return;
  const positive = (v) => (v > 0 ? v : null);
  new uPlot({ title: `Difference from dp = ${convergence.reference_dp_mm} mm`, width: Math.max(320, el.clientWidth || 600), height: CHART_HEIGHT,
    series: [{ label: 'wall time (s)' }].concat(KEYS.map(([, label], i) => ({ label, stroke: PALETTE[i % PALETTE.length], width: 2, points: { size: 8 } }))),
    scales: { x: { time: false, distr: 3 }, y: { distr: 3 } }, axes: [{ label: 'wall time (s)' }, { label: 'largest difference' }] },
  [points.map((p) => p.wall_seconds)].concat(KEYS.map(([k]) => points.map((p) => positive(p[k])))), el);
}

async function loadTrends(id) {
  const el = document.getElementById('trends');
  const { status, body } = await api(`/api/studies/${encodeURIComponent(id)}/trends`);
  if (state.route.name !== 'study' || state.route.id !== id) return;
  drawConvergence(status === 200 ? body.convergence : null);
  if (status === 501) { el.textContent = 'The trend checker is not part of this service yet.'; return; }
  if (status !== 200) { el.textContent = body.error?.message || `error ${status}`; return; }
  const claims = body.claims || body.trends || [];
  if (!Array.isArray(claims) || !claims.length) { el.textContent = 'No published claim concerns this study.'; return; }
  el.classList.remove('muted');
  // Beside each verdict: its tolerance and minimum window, and the largest density deviation and
  // most fluid particles inside a solid of the runs it rests on (docs/trends.md, "Rules").
  const basis = (c) => (typeof c.max_density_deviation === 'number'
    ? `${(100 * c.max_density_deviation).toPrecision(3)} %` : '-')
    + (typeof c.max_particles_inside_solid === 'number' ? `, ${c.max_particles_inside_solid}` : '');
  el.innerHTML = `<table><thead><tr><th>claim</th><th>figure</th><th>paper</th><th>tolerance</th><th>min window s</th><th>measured</th><th>density, inside solids</th><th>verdict</th></tr></thead><tbody>${
    claims.map((c) => `<tr><td>${esc(c.claim ?? c.id)}</td><td>${esc(c.figure)}</td><td>${esc(c.paper ?? c.expected)}</td>
      <td>${esc(c.tolerance ?? '')}</td><td>${esc(typeof c.min_window_s === 'number' ? c.min_window_s.toPrecision(3) : '')}</td>
      <td>${esc(c.summary || (typeof c.measured === 'object' ? JSON.stringify(c.measured) : c.measured))}${c.note ? ` <span class="muted">(${esc(c.note)})</span>` : ''}</td>
      <td class="${c.beyond_paper_density ? 'warn' : ''}">${esc(basis(c))}</td>
      <td class="verdict-${esc(String(c.verdict).replace(/\s+/g, '-'))}">${esc(c.verdict)}</td></tr>`).join('')}</tbody></table>`;
}

// ---------------------------------------------------------------- one run

const SCENE_KEYS = ['geometry.element', 'geometry.pitch_mm', 'geometry.stagger_deg', 'geometry.gap_mm',
  'geometry.handedness', 'fluid.fill_fraction', 'fluid.viscosity_pa_s', 'resolution.dp_mm', 'time.end_s', 'wall.model'];

function sceneValue(scene, key) {
  return key.split('.').reduce((o, k) => (o && typeof o === 'object' ? o[k] : undefined), scene);
}

async function renderRun(id) {
  const { status, body: r } = await api(`/api/runs/${encodeURIComponent(id)}`);
  if (state.route.name !== 'run' || state.route.id !== id) return;
  if (status !== 200) { view.innerHTML = `<section><p class="errors">${esc(r.error?.message || `error ${status}`)}</p><p><a href="#/">all studies</a></p></section>`; return; }
  if (!document.getElementById('run-summary')) {
    // The picture is drawn once: a run's scene never changes.
    view.innerHTML = `
      <section><h2>Run <span class="muted">${esc(id)}</span></h2><div id="run-summary"></div></section>
      <div class="charts">
        <section class="chart"><h2>Cross-section</h2>
          <img id="run-section" alt="the cross-section of the run's extruder at mid-length, impellers at their start angles"
               src="/api/runs/${encodeURIComponent(id)}/section.svg">
          <p class="muted" id="run-section-note">At mid-length, both impellers at their start angles, the fluid to its fill level
            (<code>twinmix geometry SCENE --svg</code> also draws the particles).</p></section>
        <section class="chart"><h2>Scene</h2><table id="run-scene"></table></section>
      </div>
      <section><h2>Error indicators</h2><div id="run-indicators"></div></section>
      <section><h2>Provenance</h2><table id="run-provenance"></table>
        <p><a href="/api/runs/${encodeURIComponent(id)}">the run as JSON</a> ·
           <a href="/api/runs/${encodeURIComponent(id)}/curves?format=csv">&lt;M&gt;(t) as CSV</a></p></section>`;
    document.getElementById('run-section').addEventListener('error', () => {
      document.getElementById('run-section').hidden = true;
      document.getElementById('run-section-note').textContent = 'This element has no extruder cross-section.';
    });
  }
  const studies = (r.studies || []).map((s) => `<a href="#/study/${esc(s.study_id)}">study ${esc(s.study_id)}</a> point ${esc(s.point)}`).join(', ');
  document.getElementById('run-summary').innerHTML = `
    <p><span class="state ${esc(r.status)}" id="run-status">${esc(r.status)}</span> ${bar(r.progress, r.status, r.run_id)}
      ${r.sim_time_s != null ? ` t = ${fmt(r.sim_time_s)} / ${fmt(r.end_time_s)} s` : ''}
      ${r.wall_seconds != null ? ` · ${seconds(r.wall_seconds)} of wall time` : ''}
      ${r.particles && r.particles.fluid != null ? ` · ${r.particles.fluid} fluid and ${r.particles.wall} wall particles` : ''}</p>
    ${r.error ? `<p class="flag">⚠ ${esc(r.error)}</p>` : ''}
    ${(r.warnings || []).map((w) => `<p class="warn">${esc(w)}</p>`).join('')}
    <p class="muted">${studies || 'in no study'} · attempt ${esc(r.attempt)} of ${esc(r.max_attempts)}</p>`;
  document.getElementById('run-scene').innerHTML = SCENE_KEYS.filter((k) => sceneValue(r.scene, k) !== undefined)
    .map((k) => `<tr><td>${esc(k)}</td><td class="num">${esc(paramValue(sceneValue(r.scene, k)))}</td></tr>`).join('');
  document.getElementById('run-indicators').innerHTML = indicatorTable(r.error_indicators || {}).replace('<details class="indicators">', '<details class="indicators" open>')
    || '<p class="muted">none yet: they come with the run\'s result</p>';
  // The last attempt's: code version, build and machine, one level of nesting shown flat.
  const p = (r.provenance || []).slice(-1)[0] || {};
  const flat = Object.entries(p).flatMap(([k, v]) => (v && typeof v === 'object' && !Array.isArray(v)
    ? Object.entries(v).filter(([, w]) => typeof w !== 'object').map(([j, w]) => [`${k}.${j}`, w])
    : (typeof v === 'object' ? [] : [[k, v]])));
  document.getElementById('run-provenance').innerHTML = flat.length
    ? flat.map(([k, v]) => `<tr><td>${esc(k.replace(/_/g, ' '))}</td><td>${esc(v)}</td></tr>`).join('')
    : '<tr><td class="muted">recorded when the run starts</td></tr>';
}

// ---------------------------------------------------------------- routing and live updates

function parseRoute() {
  const study = location.hash.match(/^#\/study\/([^/]+)$/);
  if (study) return { name: 'study', id: decodeURIComponent(study[1]) };
  const run = location.hash.match(/^#\/run\/([0-9a-f]+)$/);
  return run ? { name: 'run', id: run[1] } : { name: 'studies' };
}

let refreshing = false;
let again = false;
async function refresh() {
  if (refreshing) { again = true; return; }
  refreshing = true;
  try {
    if (state.route.name === 'study') await renderStudy(state.route.id);
    else if (state.route.name === 'run') await renderRun(state.route.id);
    else await renderStudies();
  } catch (e) {
    console.error(e);
  } finally {
    refreshing = false;
    // A refresh asked for meanwhile (a new route, events) runs now: the events were debounced
    // already, and a new page should not wait.
    if (again) { again = false; refresh(); }
  }
}

function scheduleRefresh() {
  clearTimeout(state.timer);
  state.timer = setTimeout(refresh, DEBOUNCE_MS);
}

function route() {
  state.route = parseRoute();
  state.runsOffset = 0;  // a study opens on its first page of runs
  view.innerHTML = '';
  refresh();
}

function connect() {
  const live = document.getElementById('live');
  const source = new EventSource('/api/events');
  source.onopen = () => { live.textContent = 'live'; live.classList.add('on'); };
  source.onerror = () => { live.textContent = 'reconnecting'; live.classList.remove('on'); };
  source.addEventListener('event', scheduleRefresh);
  source.addEventListener('progress', scheduleRefresh);
}

window.addEventListener('hashchange', route);
setInterval(refresh, POLL_MS);
route();
connect();
