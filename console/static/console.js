// testbed console: the page. Plain JavaScript, no build step; everything from the console.
'use strict';

const token = new URLSearchParams(location.search).get('token') || '';
const query = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);

let scenarios = [];
let current = null;       // the selected scenario
let runState = 'idle';
let chart = null;
let chartData = [];        // [t_s, force_N, reference_N]
let chartDirty = false;
let captures = [];
let captureIndex = -1;
let inkPoints = [];        // [stroke, x_mm, y_mm] on the paper
let inkDirty = false;
let capturesPlanned = 0;   // the program's captures (its progress)
const kMaxChartPoints = 20000;

// ---- the scenario list and its parameters --------------------------------------------------

async function loadScenarios() {
  const r = await fetch('/api/scenarios');
  const j = await r.json();
  scenarios = j.scenarios;
  const sel = $('scenario');
  sel.innerHTML = '';
  for (const s of scenarios) {
    const o = document.createElement('option');
    o.value = s.id;
    o.textContent = `${s.id}  (${s.cell === 'ur5_draw' ? 'UR5 drawing' : 'IRB120 bench'}: ${s.task || 'error'})`;
    o.disabled = !s.runnable;
    sel.appendChild(o);
  }
  sel.onchange = () => select(sel.value);
  const first = scenarios.find((s) => s.runnable);
  if (first) { sel.value = first.id; select(first.id); }
}

function select(id) {
  current = scenarios.find((s) => s.id === id) || null;
  $('scenario').value = id;
  const about = $('scenario-about');
  about.textContent = current ? (current.error || current.description) : '';
  renderParams();
  updateButtons();
  showDrawingPreview();
  // Before a run the selected scenario's devices, not connected (the run connects them).
  if (current && runState !== 'running' && runState !== 'stopping') showRig(current.devices);
  // The capture gallery belongs to the fingerprint bench (or a run that made captures).
  $('gallery').hidden = !(current && current.task === 'fingerprint_program') && !captures.length;
}

function renderParams() {
  const form = $('params');
  form.innerHTML = '';
  if (!current) return;
  for (const p of current.params) {
    const label = document.createElement('label');
    label.dataset.param = p.name;
    const title = document.createElement('span');
    title.textContent = p.label + (p.unit ? ` [${p.unit}]` : '') + ' ';
    label.appendChild(title);
    if (p.kind === 'number' || p.kind === 'integer') {
      const input = document.createElement('input');
      input.type = 'number';
      input.name = p.name;
      input.value = p.default;
      input.step = p.kind === 'integer' ? '1' : 'any';
      input.min = p.min;
      input.max = p.max;
      input.disabled = !p.editable;
      label.appendChild(input);
    } else if (p.kind === 'choice') {
      const s = document.createElement('select');
      s.name = p.name;
      for (const c of p.choices.length ? p.choices : [p.default]) {
        const o = document.createElement('option');
        o.value = o.textContent = c;
        s.appendChild(o);
      }
      s.value = p.default;
      s.onchange = showDrawingPreview;
      label.appendChild(s);
    } else if (p.kind === 'sensors') {
      label.appendChild(sensorOrderEditor(p));
    }
    if (p.note) {
      const n = document.createElement('div');
      n.className = 'note';
      n.textContent = p.note;
      label.appendChild(n);
    }
    form.appendChild(label);
  }
}

// The seed's "order in which the sensors will be tested": tick the sensors, move them up/down.
function sensorOrderEditor(p) {
  const list = document.createElement('ol');
  list.className = 'sensor-order';
  list.dataset.name = p.name;
  const order = p.default.slice();
  for (const s of p.choices) if (!order.includes(s)) order.push(s);
  for (const s of order) {
    const li = document.createElement('li');
    li.dataset.sensor = s;
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = p.default.includes(s);
    box.disabled = !p.editable;
    li.appendChild(box);
    li.appendChild(document.createTextNode(' ' + s + ' '));
    if (p.editable) {
      for (const [text, dir] of [['↑', -1], ['↓', 1]]) {
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = text;
        b.onclick = () => {
          const sib = dir < 0 ? li.previousElementSibling : li.nextElementSibling;
          if (sib) list.insertBefore(li, dir < 0 ? sib : sib.nextElementSibling);
        };
        li.appendChild(b);
      }
    }
    list.appendChild(li);
  }
  return list;
}

function readParams() {
  const params = {};
  if (!current) return params;
  for (const p of current.params) {
    if (!p.editable) continue;
    if (p.kind === 'sensors') {
      const list = document.querySelector(`ol[data-name="${p.name}"]`);
      params[p.name] = [...list.children].filter((li) => li.querySelector('input').checked)
        .map((li) => li.dataset.sensor);
    } else {
      const el = document.querySelector(`[name="${p.name}"]`);
      params[p.name] = (p.kind === 'choice') ? el.value : Number(el.value);
    }
  }
  return params;
}

function setParams(values) {
  for (const [name, v] of Object.entries(values)) {
    const list = document.querySelector(`ol[data-name="${name}"]`);
    if (list) {
      for (const li of [...list.children]) li.querySelector('input').checked = v.includes(li.dataset.sensor);
      for (const s of v.slice().reverse()) {
        const li = list.querySelector(`li[data-sensor="${s}"]`);
        if (li) list.insertBefore(li, list.firstChild);
      }
      continue;
    }
    const el = document.querySelector(`[name="${name}"]`);
    if (el) el.value = v;
  }
}

// ---- Start / Stop ----------------------------------------------------------------------------

async function post(path, body) {
  const r = await fetch(path, {
    method: 'POST',
    headers: {'Content-Type': 'application/json', 'X-Testbed-Token': token},
    body: JSON.stringify(body || {}),
  });
  let j = {};
  try { j = await r.json(); } catch (e) { /* an empty body */ }
  return {status: r.status, body: j};
}

async function start() {
  if (!current) return;
  $('request-error').textContent = '';
  const r = await post('/api/run', {scenario: current.id, params: readParams()});
  if (r.status !== 202) {
    $('request-error').textContent = `HTTP ${r.status}: ${r.body.field ? r.body.field + ': ' : ''}${r.body.error || ''}`;
    return;
  }
  $('check').dataset.mine = r.body.run;  // the run this page started (tests wait for its end)
  resetLive();
}

async function stop() {
  const r = await post('/api/stop');
  if (r.status !== 202) $('request-error').textContent = `HTTP ${r.status}: ${r.body.error || ''}`;
}

function updateButtons() {
  const running = runState === 'running' || runState === 'stopping';
  const startBtn = $('start');
  // The seed's start button: green when a test can start, yellow while one runs.
  startBtn.className = 'start ' + (running ? 'running' : 'ready');
  startBtn.textContent = running ? (runState === 'stopping' ? 'Stopping…' : 'Running…') : 'Start';
  startBtn.disabled = running || !current || !current.runnable || !token;
  $('stop').disabled = !running;
  if (!token) $('request-error').textContent = 'no token in the URL: open the address the console printed';
}

// ---- live data --------------------------------------------------------------------------------

function resetLive() {
  chartData = [];
  chartDirty = true;
  captures = [];
  captureIndex = -1;
  inkPoints = [];
  inkDirty = true;
  $('thumbs').innerHTML = '';
  $('capture-image').removeAttribute('src');
  $('capture-info').textContent = 'no capture yet';
  $('capture-count').textContent = '0';
  $('capture-image').hidden = true;
  $('gallery').hidden = !(current && current.task === 'fingerprint_program');
  $('frame').hidden = true;
  updateCheck();
}

function addSamples(s) {
  for (let i = 0; i < s.t.length; ++i) chartData.push([s.t[i], s.f[i], s.r[i]]);
  if (chartData.length > kMaxChartPoints) chartData = chartData.filter((_, i) => i % 2 === 0);
  chartDirty = true;
}

function drawChart() {
  if (!chartDirty) return;
  chartDirty = false;
  const data = chartData.length ? chartData : [[0, null, null]];
  if (!chart) {
    chart = new Dygraph($('chart'), data, {
      labels: ['t [s]', 'force [N]', 'reference [N]'],
      xlabel: 't [s]', ylabel: 'N', connectSeparatedPoints: false,
      colors: ['#1f5fa8', '#d2691e'], strokeWidth: 1.2, legend: 'always',
    });
  } else {
    chart.updateOptions({file: data});
  }
  updateCheck();
}

function addCapture(c) {
  captures.push(c);
  $('gallery').hidden = false;
  const img = document.createElement('img');
  img.src = c.url;
  img.title = `#${c.index} ${c.sensor}`;
  const k = captures.length - 1;
  img.onclick = () => showCapture(k);
  $('thumbs').appendChild(img);
  showCapture(k);
}

const fmt = (v, d) => (v === null || v === undefined) ? '—' : Number(v).toFixed(d);

function showCapture(k) {
  if (k < 0 || k >= captures.length) return;
  captureIndex = k;
  const c = captures[k];
  $('capture-image').src = c.url;
  $('capture-image').hidden = false;
  const p = c.pose || [];
  $('capture-info').textContent =
    `#${c.index} on ${c.sensor}: ${fmt(c.force_N, 2)} N at capture (reference ${fmt(c.force_ref_N, 2)} N${c.force_is_true ? ', true force' : ', measured'}); ` +
    `t = ${fmt(c.t_s, 2)} s; tip [${fmt(p[0] * 1e3, 1)}, ${fmt(p[1] * 1e3, 1)}, ${fmt(p[2] * 1e3, 1)}] mm, ` +
    `rpy [${fmt(p[3], 3)}, ${fmt(p[4], 3)}, ${fmt(p[5], 3)}] rad`;
  [...$('thumbs').children].forEach((t, i) => t.classList.toggle('current', i === k));
  $('capture-count').textContent = `${k + 1} / ${captures.length}` +
    (capturesPlanned ? ` (program: ${captures.length} of ${capturesPlanned} taken)` : '');
  updateCheck();
}

function showDrawingPreview() {
  const img = $('drawing-image');
  const canvas = $('paper');
  const drawing = current && current.cell === 'ur5_draw';
  canvas.hidden = !drawing;
  const sel = document.querySelector('[name="image"]');
  if (drawing && sel) {
    img.src = '/scenario-files/' + sel.value;
    img.hidden = false;
  } else {
    img.hidden = true;
  }
  inkDirty = true;
}

// The paper as the pen draws it: ink points (paper frame, mm) on the sheet, to scale.
function drawPaper() {
  if (!inkDirty) return;
  inkDirty = false;
  const canvas = $('paper');
  if (canvas.hidden || !current || !current.drawing) return;
  const [w_m, h_m] = current.drawing.paper_size_m;
  const ctx = canvas.getContext('2d');
  const scale = Math.min(canvas.width / (w_m * 1e3), canvas.height / (h_m * 1e3));
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.strokeStyle = '#999';
  ctx.strokeRect(0, 0, w_m * 1e3 * scale, h_m * 1e3 * scale);
  ctx.strokeStyle = '#111';
  ctx.lineWidth = 1;
  let prev = null;
  ctx.beginPath();
  for (const [stroke, x, y] of inkPoints) {
    const px = (x + w_m * 500) * scale, py = (h_m * 500 - y) * scale;
    if (prev && prev[0] === stroke) ctx.lineTo(px, py); else ctx.moveTo(px, py);
    prev = [stroke];
  }
  ctx.stroke();
  updateCheck();
}

// The rig panel: each device, its backend and the seed's light.
function showRig(devices) {
  const rig = $('rig');
  rig.innerHTML = '';
  for (const d of devices) {
    const li = document.createElement('li');
    const light = document.createElement('span');
    light.className = 'light ' + (d.light || 'red');
    li.appendChild(light);
    const kind = d.about && d.about.known ? (d.about.simulated ? 'simulated' : 'no physics or hardware') : '';
    li.appendChild(document.createTextNode(` ${d.device}: ${d.backend}${kind ? ' (' + kind + ')' : ''}`));
    if (d.about && d.about.summary) li.title = d.about.summary;
    rig.appendChild(li);
  }
}

function showState(j) {
  runState = j.state;
  capturesPlanned = j.run ? (j.run.captures_planned || 0) : 0;
  $('run-state').textContent = j.run ? `${j.state}: ${j.run.name}` : j.state;
  if (j.devices && j.devices.length) showRig(j.devices);
  const result = $('run-result');
  const report = $('report-link');
  const folder = $('folder-link');
  if (j.run) {
    folder.href = j.run.folder_url;
    folder.hidden = false;
    $('output').textContent = (j.run.output || []).join('\n');
  }
  if (j.run && j.run.exit_code !== undefined) {
    result.textContent = `exit ${j.run.exit_code}: ${j.run.meaning}` + (j.run.message ? `\n${j.run.message}` : '');
    result.className = j.run.exit_code === 0 ? '' : 'error';
    if (j.run.report_url) { report.href = j.run.report_url; report.hidden = false; } else { report.hidden = true; }
  } else {
    result.textContent = '';
    report.hidden = true;
  }
  $('check').dataset.state = j.state;
  $('check').dataset.run = j.run ? j.run.name : '';
  $('check').dataset.exit = j.run && j.run.exit_code !== undefined ? j.run.exit_code : '';
  $('check').dataset.report = report.hidden ? '' : report.getAttribute('href');
  updateButtons();
}

function showLive(live) {
  if (!live) return;
  chartData = [];
  addSamples(live.samples);
  captures = [];
  $('thumbs').innerHTML = '';
  for (const c of live.captures) addCapture(c);
  inkPoints = live.ink.slice();
  inkDirty = true;
  if (live.frame) { $('frame').src = live.frame; $('frame').hidden = false; }
  showProgress(live);
}

function showProgress(s) {
  const phase = s.phase === null || s.phase === undefined ? '' : `, phase ${s.phase}`;
  $('progress').textContent = s.t_s === null || s.t_s === undefined ? '' :
    `t = ${Number(s.t_s).toFixed(2)} s${phase}, ${s.rows} log rows` +
    (capturesPlanned ? `; captures ${captures.length} / ${capturesPlanned}` : '');
}

function updateCheck() {
  const c = $('check');
  c.dataset.points = chartData.length;
  c.dataset.captures = captures.length;
  c.dataset.ink = inkPoints.length;
}

// For tests (the DevTools protocol reads it): what the page shows, in numbers.
window.consoleCheck = () => ({...$('check').dataset});

function listen() {
  const es = new EventSource('/api/events');
  es.onopen = () => { $('stream-state').className = 'light green'; $('stream-text').textContent = 'live'; };
  es.onerror = () => { $('stream-state').className = 'light yellow'; $('stream-text').textContent = 'reconnecting…'; };
  es.addEventListener('snapshot', (e) => { const j = JSON.parse(e.data); showState(j); showLive(j.live); });
  es.addEventListener('state', (e) => showState(JSON.parse(e.data)));
  es.addEventListener('samples', (e) => { const s = JSON.parse(e.data); addSamples(s); showProgress(s); });
  es.addEventListener('capture', (e) => addCapture(JSON.parse(e.data)));
  es.addEventListener('ink', (e) => { inkPoints.push(...JSON.parse(e.data).points); inkDirty = true; });
  es.addEventListener('frame', (e) => { $('frame').src = JSON.parse(e.data).url; $('frame').hidden = false; });
  es.addEventListener('output', (e) => {
    const o = JSON.parse(e.data);
    const out = $('output');
    out.textContent = (out.textContent + '\n' + o.line).split('\n').slice(-40).join('\n').trim();
  });
}

async function main() {
  $('start').onclick = start;
  $('stop').onclick = stop;
  $('capture-prev').onclick = () => showCapture(captureIndex - 1);
  $('capture-next').onclick = () => showCapture(captureIndex + 1);
  listen();
  await loadScenarios();
  // Redraw at most 10 times a second whatever the event rate.
  setInterval(() => { drawChart(); drawPaper(); }, 100);
  // Test hook: select a scenario, fill the fields, and press the page's own Start button.
  const auto = query.get('autostart');
  if (auto) {
    select(auto);
    if (query.get('params')) setParams(JSON.parse(query.get('params')));
    $('start').click();
  }
}

main();
