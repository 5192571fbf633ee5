// dexplan plan viewer: the page script embedded in plan.html. Reads the VIEW JSON from
// <script id="dexplan-data" type="application/json"> and builds the page inside #dexplan-viewer.
import uplotCss from 'uplot/dist/uPlot.min.css';
import css from './style.css';
import { buildModel, fmtNum, isNum } from './plan.js';
import { COLORS, createView3D, fingerColor } from './view3d.js';
import { createPlots } from './plots.js';

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
const STEPS_PER_SECOND = 10; // at speed 1x

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text != null) e.textContent = text;
  return e;
}

// Button icons as inline SVG (no fonts needed): paths in a 16x16 box.
const ICONS = {
  first: 'M3 3h2v10H3z M13 3v10L6 8z',
  prev: 'M12 3v10L4 8z',
  play: 'M4 2.5v11L13 8z',
  pause: 'M4 3h3v10H4z M9 3h3v10H9z',
  next: 'M4 3v10l8-5z',
  last: 'M11 3h2v10h-2z M3 3v10l7-5z',
};

function svgIcon(name) {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '16');
  svg.setAttribute('height', '16');
  svg.setAttribute('aria-hidden', 'true');
  const p = document.createElementNS(ns, 'path');
  p.setAttribute('d', ICONS[name]);
  p.setAttribute('fill', 'currentColor');
  svg.appendChild(p);
  return svg;
}

function injectStyle() {
  const style = document.createElement('style');
  style.id = 'dexplan-viewer-style';
  style.textContent = uplotCss + '\n' + css;
  document.head.appendChild(style);
}

function fingerChip(i, relocating) {
  const c = el('span', 'dx-chip' + (relocating ? ' dx-chip-reloc' : ''), 'F' + i);
  c.style.setProperty('--chip', relocating ? COLORS.relocating : fingerColor(i));
  return c;
}

function fmt(v, digits = 4) {
  const s = fmtNum(v, digits);
  return s === null ? '--' : s;
}

function legendItem(color, label, kind) {
  const item = el('span', 'dx-legend-item');
  const sw = el('span', 'dx-swatch dx-swatch-' + (kind || 'box'));
  sw.style.setProperty('--sw', color);
  item.append(sw, document.createTextNode(label));
  return item;
}

function readInitialFrame() {
  try {
    const v = new URLSearchParams(window.location.search).get('frame');
    if (v === null || v.trim() === '') return 0;
    const k = Math.floor(Number(v));
    return Number.isFinite(k) ? k : 0;
  } catch (e) {
    return 0;
  }
}

function showFatal(root, text) {
  root.textContent = '';
  const d = el('div', 'dx-fatal', text);
  root.appendChild(d);
  window.dexplanViewer = { frameCount: 0, frame: 0, setFrame: () => 0, objectScreenPosition: () => null, error: text };
  document.body.dataset.ready = '1';
  document.body.dataset.frame = '0';
}

function boot() {
  injectStyle();
  let root = document.getElementById('dexplan-viewer');
  if (!root) {
    root = el('div');
    root.id = 'dexplan-viewer';
    document.body.appendChild(root);
  }
  let view;
  try {
    const data = document.getElementById('dexplan-data');
    if (!data) throw new Error('the page has no <script id="dexplan-data">');
    view = JSON.parse(data.textContent);
  } catch (e) {
    showFatal(root, 'The plan data of this page could not be read: ' + (e && e.message ? e.message : e));
    return;
  }
  const model = buildModel(view);
  const n = model.steps.length;
  const plan = model.plan;

  // ---- layout ----
  root.textContent = '';
  root.classList.add('dx-root');
  const header = el('header', 'dx-header');
  header.appendChild(el('h1', 'dx-title', model.title));
  const badge = el('span', 'dx-badge ' + (model.found ? 'dx-badge-ok' : 'dx-badge-bad'), model.found ? 'plan found' : 'no plan found');
  header.appendChild(badge);
  const headInfo = el('span', 'dx-head-info');
  const bits = [];
  if (isNum(model.summary.steps) || n) bits.push(`${isNum(model.summary.steps) ? model.summary.steps : n} steps`);
  bits.push(`${model.numFingers} finger${model.numFingers === 1 ? '' : 's'}`);
  if (plan.timings && isNum(plan.timings.total_time_s)) bits.push(`planned in ${fmt(plan.timings.total_time_s, 3)} s`);
  headInfo.textContent = bits.join(' \u00b7 ');
  header.appendChild(headInfo);
  root.appendChild(header);

  if (model.message) root.appendChild(el('div', 'dx-message', model.message));

  const main = el('div', 'dx-main');
  const left = el('div', 'dx-left');
  const viewBox = el('div', 'dx-view');
  left.appendChild(viewBox);

  // Controls.
  const controls = el('div', 'dx-controls');
  const mkBtn = (icon, title) => {
    const b = el('button', 'dx-btn');
    b.type = 'button';
    b.title = title;
    b.setAttribute('aria-label', title);
    if (icon) b.appendChild(svgIcon(icon));
    controls.appendChild(b);
    return b;
  };
  const bFirst = mkBtn('first', 'First step (Home)');
  const bPrev = mkBtn('prev', 'Step back (Left)');
  const bPlay = mkBtn('play', 'Play / pause (Space)');
  bPlay.classList.add('dx-play');
  const bNext = mkBtn('next', 'Step forward (Right)');
  const bLast = mkBtn('last', 'Last step (End)');
  const slider = el('input', 'dx-slider');
  slider.type = 'range';
  slider.min = '0';
  slider.max = String(Math.max(0, n - 1));
  slider.step = '1';
  slider.value = '0';
  slider.setAttribute('aria-label', 'step');
  controls.appendChild(slider);
  const stepLabel = el('span', 'dx-step-label', '');
  controls.appendChild(stepLabel);
  const speedSel = el('select', 'dx-speed');
  speedSel.title = 'Playback speed ([ slower, ] faster)';
  speedSel.setAttribute('aria-label', 'playback speed');
  for (const s of SPEEDS) {
    const o = el('option', null, `${s}\u00d7`);
    o.value = String(s);
    speedSel.appendChild(o);
  }
  speedSel.value = '1';
  controls.appendChild(speedSel);
  const forceSel = el('select', 'dx-speed dx-force');
  forceSel.title = 'Length of the force arrows (1\u00d7: the largest force in the plan is a quarter of the object\'s size)';
  forceSel.setAttribute('aria-label', 'force arrow scale');
  for (const s of [0.5, 1, 2, 4, 8, 16]) {
    const o = el('option', null, `forces ${s}\u00d7`);
    o.value = String(s);
    forceSel.appendChild(o);
  }
  forceSel.value = '1';
  controls.appendChild(forceSel);
  const bReset = mkBtn(null, 'Reset the camera (R)');
  bReset.textContent = 'Reset view';
  bReset.classList.add('dx-reset');
  left.appendChild(controls);
  left.appendChild(
    el(
      'div',
      'dx-help',
      'Space play/pause \u00b7 \u2190 / \u2192 step \u00b7 Home / End first / last \u00b7 [ / ] slower / faster \u00b7 R reset view \u00b7 ' +
        'drag orbit, right-drag pan, wheel zoom \u00b7 click a plot to pick a step',
    ),
  );

  // Info panel: the current step and the plan summary.
  const info = el('div', 'dx-info');
  const stepInfo = el('dl', 'dx-kv dx-step-info');
  const planInfo = el('dl', 'dx-kv dx-plan-info');
  const kv = (dl, key) => {
    dl.appendChild(el('dt', null, key));
    const dd = el('dd');
    dl.appendChild(dd);
    return dd;
  };
  const fStep = kv(stepInfo, 'Step');
  const fTimestep = kv(stepInfo, 'Timestep');
  const fRelocation = kv(stepInfo, 'Relocation step');
  const fMode = kv(stepInfo, 'Environment mode');
  const fEnv = kv(stepInfo, 'Environment contacts');
  const fFingers = kv(stepInfo, 'Fingers in contact');
  const fReloc = kv(stepInfo, 'Relocating fingers');
  const sum = model.summary;
  const rew = model.rewards;
  kv(planInfo, 'Steps').textContent = isNum(sum.steps) ? String(sum.steps) : String(n);
  kv(planInfo, 'Relocations').textContent = isNum(sum.relocations) ? String(sum.relocations) : '--';
  kv(planInfo, 'Env. contact changes').textContent = isNum(sum.environment_contact_changes) ? String(sum.environment_contact_changes) : '--';
  kv(planInfo, 'Level-1 reward').textContent = fmt(rew.level1);
  kv(planInfo, 'Level-2 reward').textContent = fmt(rew.level2);
  const search = plan.search && typeof plan.search === 'object' ? plan.search : {};
  const sb = [];
  if (isNum(search.level1_iterations)) sb.push(`${search.level1_iterations} iterations`);
  if (isNum(search.level2_searches)) sb.push(`${search.level2_searches} Level-2 searches`);
  if (sb.length) kv(planInfo, 'Search').textContent = sb.join(', ');
  const legend = el('div', 'dx-legend');
  legend.append(
    legendItem(COLORS.object, 'object', 'box'),
    legendItem(COLORS.goal, 'goal', 'outline'),
    legendItem(COLORS.path, 'path', 'line'),
    legendItem(COLORS.envContact, 'env. contact + normal', 'dot'),
    legendItem(COLORS.envForce, 'env. force', 'line'),
  );
  if (model.robot) {
    const solid = model.robot.parts.find((p) => p.opacity >= 0.5);
    legend.append(legendItem(solid ? solid.color : COLORS.robot, 'robot', 'box'));
  }
  if (model.numFingers <= 8) {
    for (let i = 0; i < model.numFingers; i++) legend.append(legendItem(fingerColor(i), 'F' + i, 'dot'));
  } else {
    // Many fingers (a 64-robot delta array): one small numbered chip each, in a grid, in the fingers' colours.
    const grid = el('div', 'dx-finger-grid');
    grid.title = `fingers F0 to F${model.numFingers - 1}`;
    for (let i = 0; i < model.numFingers; i++) {
      const c = el('span', 'dx-finger-cell', String(i));
      c.style.setProperty('--chip', fingerColor(i));
      grid.appendChild(c);
    }
    const item = el('span', 'dx-legend-item dx-legend-fingers');
    item.append(el('span', 'dx-legend-label', `fingers F0\u2013F${model.numFingers - 1}`), grid);
    legend.append(item);
  }
  legend.append(legendItem(COLORS.relocating, 'relocating', 'dot'));
  info.append(stepInfo, planInfo);
  left.appendChild(info);

  const side = el('aside', 'dx-side');
  const plotsBox = el('div', 'dx-plots');
  side.append(legend, plotsBox);
  main.append(left, side);
  root.appendChild(main);

  // ---- views ----
  const view3d = createView3D(viewBox, model);
  let frame = 0;
  const plots = createPlots(plotsBox, model, (k) => {
    pause();
    setFrame(k);
  });
  plots.resize(); // the side column may have grown a scroll bar while the plots were added

  function updateInfo() {
    const step = model.steps[frame];
    if (!step) {
      fStep.textContent = 'no steps';
      for (const f of [fTimestep, fRelocation, fMode, fEnv, fFingers, fReloc]) f.textContent = '--';
      stepLabel.textContent = '-- / --';
      return;
    }
    fStep.textContent = `${frame} of ${n - 1}`;
    fRelocation.textContent = step.relocation ? 'yes (the object holds still)' : 'no';
    stepLabel.textContent = `${frame} / ${n - 1}`;
    fTimestep.textContent = step.timestep === null ? '--' : String(step.timestep);
    fMode.textContent = '';
    fMode.appendChild(el('code', 'dx-mode', step.mode || '(none)'));
    fEnv.textContent = String(step.env.length);
    fFingers.textContent = `${step.active.length} of ${model.numFingers}${step.active.length ? ': ' : ''}`;
    for (const i of step.active) fFingers.appendChild(fingerChip(i, step.relocating.includes(i)));
    fReloc.textContent = step.relocating.length ? '' : 'none';
    for (const i of step.relocating) {
      fReloc.appendChild(fingerChip(i, true));
      if (!step.fingers[i]) fReloc.appendChild(document.createTextNode('(lifted) '));
    }
  }

  function clampFrame(k) {
    k = Math.floor(Number(k));
    if (!Number.isFinite(k)) k = 0;
    return Math.max(0, Math.min(Math.max(0, n - 1), k));
  }

  function setFrame(k) {
    k = clampFrame(k);
    frame = k;
    updateInfo();
    view3d.resize(); // the info panel may have changed the view's height
    view3d.setFrame(k);
    view3d.render();
    plots.setFrame(k);
    slider.value = String(k);
    document.body.dataset.frame = String(k);
    return k;
  }

  // ---- playback ----
  let playing = false;
  let rafId = 0;
  let lastT = 0;
  let acc = 0;
  function speed() {
    return Number(speedSel.value) || 1;
  }
  function tick(t) {
    if (!playing) return;
    const dt = Math.min(0.25, Math.max(0, (t - lastT) / 1000));
    lastT = t;
    acc += dt * STEPS_PER_SECOND * speed();
    if (acc >= 1) {
      const adv = Math.floor(acc);
      acc -= adv;
      const next = Math.min(n - 1, frame + adv);
      setFrame(next);
      if (next >= n - 1) {
        pause();
        return;
      }
    }
    rafId = requestAnimationFrame(tick);
  }
  function play() {
    if (n < 2 || playing) return;
    if (frame >= n - 1) setFrame(0);
    playing = true;
    acc = 0;
    lastT = performance.now();
    bPlay.replaceChildren(svgIcon('pause'));
    bPlay.classList.add('dx-playing');
    rafId = requestAnimationFrame(tick);
  }
  function pause() {
    playing = false;
    if (rafId) cancelAnimationFrame(rafId);
    rafId = 0;
    bPlay.replaceChildren(svgIcon('play'));
    bPlay.classList.remove('dx-playing');
  }
  function toggle() {
    if (playing) pause();
    else play();
  }
  function changeSpeed(d) {
    const i = Math.max(0, Math.min(SPEEDS.length - 1, SPEEDS.indexOf(speed()) + d));
    speedSel.value = String(SPEEDS[i]);
  }

  bFirst.addEventListener('click', () => (pause(), setFrame(0)));
  bPrev.addEventListener('click', () => (pause(), setFrame(frame - 1)));
  bPlay.addEventListener('click', toggle);
  bNext.addEventListener('click', () => (pause(), setFrame(frame + 1)));
  bLast.addEventListener('click', () => (pause(), setFrame(n - 1)));
  forceSel.addEventListener('change', () => {
    view3d.setForceMultiplier(Number(forceSel.value) || 1);
    view3d.render();
  });
  bReset.addEventListener('click', () => (view3d.resetCamera(), view3d.render()));
  slider.addEventListener('input', () => (pause(), setFrame(Number(slider.value))));
  if (n === 0) for (const c of [bFirst, bPrev, bPlay, bNext, bLast, slider]) c.disabled = true;

  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    const tag = t && t.tagName;
    if (tag === 'SELECT' || tag === 'TEXTAREA' || (tag === 'INPUT' && t.type !== 'range') || (t && t.isContentEditable)) return;
    let handled = true;
    switch (e.key) {
      case ' ':
      case 'Spacebar':
        toggle();
        break;
      case 'ArrowLeft':
        pause();
        setFrame(frame - 1);
        break;
      case 'ArrowRight':
        pause();
        setFrame(frame + 1);
        break;
      case 'Home':
        pause();
        setFrame(0);
        break;
      case 'End':
        pause();
        setFrame(n - 1);
        break;
      case '[':
        changeSpeed(-1);
        break;
      case ']':
        changeSpeed(1);
        break;
      case 'r':
      case 'R':
        view3d.resetCamera();
        view3d.render();
        break;
      default:
        handled = false;
    }
    if (handled) {
      e.preventDefault();
      // A focused button would also take Space as a click (on key up): leave the keys to this handler.
      if (tag === 'BUTTON') t.blur();
    }
  });

  let resizePending = false;
  window.addEventListener('resize', () => {
    if (resizePending) return;
    resizePending = true;
    requestAnimationFrame(() => {
      resizePending = false;
      if (view3d.resize()) view3d.render();
      plots.resize();
    });
  });

  // ---- test hooks ----
  window.dexplanViewer = {
    frameCount: n,
    get frame() {
      return frame;
    },
    setFrame,
    objectScreenPosition: () => view3d.objectScreenPosition(),
    objectScreenBox: () => view3d.objectScreenBox(),
    robotScreenParts: () => view3d.robotScreenParts(),
    setRobotVisible: (visible) => {
      view3d.setRobotVisible(visible);
      view3d.render();
    },
    play,
    pause,
  };

  // First complete render of the requested frame, synchronously (no reliance on requestAnimationFrame). The camera
  // is framed once the layout has its final size.
  frame = clampFrame(readInitialFrame());
  updateInfo();
  view3d.resize();
  view3d.resetCamera();
  setFrame(frame);
  document.body.dataset.ready = '1';
}

function start() {
  try {
    boot();
  } catch (e) {
    const root = document.getElementById('dexplan-viewer') || document.body;
    showFatal(root, 'The plan viewer failed: ' + (e && e.message ? e.message : e));
    throw e;
  }
}

if (document.readyState === 'loading' && !document.getElementById('dexplan-data')) {
  document.addEventListener('DOMContentLoaded', start);
} else {
  start();
}
