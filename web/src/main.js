// The workbench page: open a mesh, mark spots and contours on it, run the library's commands
// on the server and look at what they made (docs/workbench.md).

import * as THREE from 'three';
import { Session } from './api.js';
import { Annotations } from './tools.js';
import { Viewer, colours, heatColour, partColour } from './viewer.js';

const $ = (id) => document.getElementById(id);
const viewer = new Viewer($('view'));
const annotations = new Annotations(viewer, listInput, (contour) => state.session.paths(contour));
const state = { session: null, mesh: null, info: null, job: null, values: {}, snakes: null, smoothed: null, opened: 0 };
window.workbench = { state, viewer, annotations, THREE };  // for the browser tests and the console

function showError(error) {
  $('error').textContent = error ? String(error.message || error) : '';
  $('error').hidden = !error;
}

async function guarded(action) {
  showError(null);
  try {
    await action();
  } catch (error) {
    showError(error);
  }
}

function element(tag, text, attributes = {}) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  Object.assign(e, attributes);
  return e;
}

// --- the mesh ---------------------------------------------------------------------------

async function listMeshes() {
  const { meshes } = await state.session.meshes();
  $('mesh-list').replaceChildren(...meshes.map((name) => element('option', name, { value: name })));
  $('open').disabled = meshes.length === 0;
}

async function showMesh(info) {
  state.info = info;
  state.mesh = await state.session.mesh();
  annotations.clear();
  annotations.edge = info.mean_edge_length;
  viewer.setMesh(state.mesh);
  viewer.setWireframe($('wireframe').checked);
  $('result').hidden = true;
  const rows = [['name', info.name], ['vertices', info.vertices], ['faces', info.faces],
                ['components', info.components], ['boundary loops', info.boundary_loops],
                ['genus', info.genus], ['manifold', info.manifold ? 'yes' : 'no'],
                ['mean edge', info.mean_edge_length.toPrecision(4)],
                ['diagonal', info.bounding_box ? info.bounding_box.diagonal.toPrecision(4) : '-']];
  $('info').replaceChildren(...rows.flatMap(([k, v]) => [element('dt', k), element('dd', String(v))]));
  annotations.changed();
  state.opened = (state.opened || 0) + 1;  // meshes shown so far
}

$('open').onclick = () => guarded(async () => showMesh(await state.session.open($('mesh-list').value)));
$('upload').onchange = (e) => guarded(async () => {
  const file = e.target.files[0];
  e.target.value = '';
  if (file) await showMesh(await state.session.upload(file));
});
$('wireframe').onchange = () => viewer.setWireframe($('wireframe').checked);

// --- spots and contours -------------------------------------------------------------------

const hints = {
  view: 'Drag to orbit, right-drag to pan, wheel to zoom.',
  relief: 'Press on the relief and drag out the spot\'s radius; drag a spot\'s centre to move it.',
  background: 'Press on the background and drag out the spot\'s radius; drag a spot\'s centre to move it.',
  contour: 'Click to add points, drag a point to move it, double-click one to delete it; "End contour" starts the next one.',
};
for (const radio of document.querySelectorAll('input[name=tool]')) {
  radio.onchange = () => {
    annotations.setTool(radio.value);
    $('hint').textContent = hints[radio.value];
  };
}
$('closed').onchange = () => { annotations.closedContours = $('closed').checked; };
$('finish').onclick = () => annotations.finishContour();
$('undo').onclick = () => annotations.undoPoint();

function listInput() {
  $('spots').replaceChildren(...annotations.spots.map((s, i) => {
    const li = element('li', `${s.kind} spot, radius `);
    li.append(element('input', undefined, {
      type: 'number', min: 0, step: 'any', value: s.radius.toPrecision(3), className: 'radius',
      ariaLabel: `radius of spot ${i + 1}`,
      onchange: (e) => {
        const r = Number(e.target.value);
        if (r > 0) { s.radius = r; annotations.changed(); }
      },
    }));
    li.append(element('button', 'delete', { onclick: () => annotations.removeSpot(i) }));
    return li;
  }));
  $('contours').replaceChildren(...annotations.contours.map((c, i) => {
    const li = element('li', `${c.closed ? 'closed' : 'open'} contour, ${c.points.length} points${c.pathError ? `: ${c.pathError}` : ''}`);
    li.append(element('button', 'delete', { onclick: () => annotations.removeContour(i) }));
    return li;
  }));
}

function save(name, json) {
  const link = element('a', '', {
    href: URL.createObjectURL(new Blob([JSON.stringify(json, null, 1)], { type: 'application/json' })),
    download: name,
  });
  link.click();
  URL.revokeObjectURL(link.href);
}

async function readJson(input) {
  const file = input.files[0];
  input.value = '';
  if (!file) return null;
  try {
    return JSON.parse(await file.text());
  } catch (error) {
    throw new Error(`${file.name}: not JSON (${error.message})`);
  }
}

$('load-spots').onchange = (e) => guarded(async () => {
  const json = await readJson(e.target);
  if (json) annotations.loadSpots(json, state.mesh.positions);
});
$('load-contour').onchange = (e) => guarded(async () => {
  const json = await readJson(e.target);
  if (json) annotations.loadContours(json);
});
$('save-spots').onclick = () => save('spots.json', annotations.spotsJson());
$('save-contour').onclick = () => save('contour.json', annotations.contourJson());

// --- jobs -----------------------------------------------------------------------------------

function number(id) {
  const v = $(id).value;
  return v === '' ? undefined : Number(v);
}

function jobRequest(kind) {
  const spots = annotations.spots.length ? annotations.spotsJson() : null;
  switch (kind) {
    case 'classify':
      return { kind, spots };
    case 'extract': {
      const options = { method: $('method').value };
      if (number('relief-height') !== undefined) options.relief_height = number('relief-height');
      return { kind, spots, contour: annotations.contourJson(), options };
    }
    case 'partition': {
      const options = { levels: number('part-levels') ?? 1 };
      if (number('k') !== undefined) options.k = number('k');
      return { kind, options };
    }
    default:
      return { kind, options: { faces: number('faces'), levels: number('remesh-levels') ?? 0 } };
  }
}

async function run(kind) {
  if (!state.mesh) throw new Error('open a mesh first');
  const submitted = await state.session.submit(jobRequest(kind));
  state.job = submitted;
  $('progress').hidden = false;
  $('stage').textContent = 'queued';
  for (const b of document.querySelectorAll('[id^=run-]')) b.disabled = true;
  try {
    const job = await state.session.follow(submitted.id, (j) => {
      state.job = j;
      $('stage').textContent = j.stage ? `${j.stages}: ${j.stage}` : j.state;
    });
    await showResult(job);
  } finally {
    $('progress').hidden = true;
    for (const b of document.querySelectorAll('[id^=run-]')) b.disabled = false;
  }
}

for (const kind of ['classify', 'extract', 'partition', 'remesh']) {
  $(`run-${kind}`).onclick = () => guarded(() => run(kind));
}
$('cancel').onclick = () => guarded(() => state.job && state.session.cancel(state.job.id));

// --- results --------------------------------------------------------------------------------

const painters = {
  none: () => () => colours.surface,
  classification: (v) => (i) => (v.outliers[i] ? colours.outlier : v.labels[i] ? colours.relief : colours.background),
  'decision values': (v) => (i) => heatColour(v.decision_values[i], 1.5),
  relief: (v) => (i) => (v.labels[i] ? colours.relief : colours.background),
  parts: (v) => (_, f) => partColour(v.parts[f]),
};

function paint() {
  const by = $('colour-by').value;
  viewer.paint((painters[by] || painters.none)(state.values), by === 'parts');
}
$('colour-by').onchange = paint;

const phases = ['coarse', 'on_wall', 'optimised', 'final'];
function drawSnake() {
  const phase = phases[Number($('phase').value)];
  $('phase-name').textContent = phase;
  annotations.curves = state.snakes ? state.snakes[phase] || [] : [];
  annotations.changed();
}
$('phase').oninput = drawSnake;

$('smoothed').onchange = () => viewer.setPositions($('smoothed').checked ? state.smoothed : state.mesh.positions);

async function showLevel() {
  const name = $('level').value;
  annotations.levels = name ? Viewer.parsePly(await state.session.file(state.job.id, name)) : null;
  annotations.changed();
}
$('level').onchange = () => guarded(showLevel);

function summary(job) {
  const r = job.report || {};
  const count = (v) => (v ? v.reduce((n, x) => n + (x > 0), 0) : 0);
  switch (job.kind) {
    case 'classify':
      return `${count(state.values.labels)} of ${state.info.vertices} vertices relief; kappa ${r.kappa.training.toFixed(3)} on the training vertices, ${r.kappa.cross_validation.toFixed(3)} by cross-validation`;
    case 'extract':
      return job.state === 'done'
        ? `relief (${r.method}): ${count(state.values.labels)} of ${state.info.vertices} vertices`
        : 'no relief';
    case 'partition':
      return `${r.parts} parts`;
    default:
      return `${(r.levels || []).map((l) => l.faces).join(', ')} faces`;
  }
}

async function showResult(job) {
  state.values = {};
  state.snakes = null;
  state.smoothed = null;
  annotations.curves = [];
  annotations.levels = null;
  if ($('smoothed').checked) {
    $('smoothed').checked = false;
    viewer.setPositions(state.mesh.positions);
  }
  if (job.state === 'cancelled') throw new Error('cancelled');
  if (job.state === 'failed') throw new Error(job.error);
  for (const name of job.values) state.values[name] = await state.session.values(job.id, name);
  const files = job.files || [];
  if (files.includes('snake.json')) state.snakes = await state.session.file(job.id, 'snake.json');
  if (files.includes('smoothed.ply')) {
    const smoothed = Viewer.parsePly(await state.session.file(job.id, 'smoothed.ply')).attributes.position.array;
    // a scan extracted on a proxy was smoothed there: another mesh, not shown over this one
    if (smoothed.length === state.mesh.positions.length) state.smoothed = smoothed;
  }
  const colourings = { classify: ['classification', 'decision values', 'none'],
                       extract: state.values.labels ? ['relief', 'none'] : ['none'],
                       partition: ['parts', 'none'], remesh: ['none'] }[job.kind];
  $('colour-by').replaceChildren(...colourings.map((c) => element('option', c)));
  $('phase-row').hidden = !state.snakes;
  $('smoothed-row').hidden = !state.smoothed;
  const levels = files.filter((f) => /^level\d+\.ply$/.test(f));
  $('level-row').hidden = levels.length === 0;
  $('level').replaceChildren(...levels.map((l) => element('option', l)));
  $('summary').textContent = summary(job);
  const problems = [...(job.report?.problems || [])];
  if (job.state === 'no_result') problems.unshift(job.error);
  $('problems').replaceChildren(...problems.map((p) => element('li', p)));
  $('report').textContent = JSON.stringify(job.report, null, 1);
  $('downloads').replaceChildren(...files.map((f) => {
    const li = element('li');
    li.append(element('a', f, { href: state.session.fileUrl(job.id, f), download: f }));
    return li;
  }));
  $('result').hidden = false;
  paint();
  if (state.snakes) drawSnake();
  if (levels.length) await showLevel();
  annotations.changed();
}

guarded(async () => {
  state.session = await Session.create();
  await listMeshes();
});
