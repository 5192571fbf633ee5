// The plots beside the 3D view (uPlot): object position, orientation, contacts, forces (x = the time in seconds
// where the plan is timed, else the step index, with a marker at the current step; click or drag to pick a step)
// and the search's reward per Level-1 iteration.
import uPlot from 'uplot';
import { COLORS } from './view3d.js';

const HEIGHT = 150;

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text != null) e.textContent = text;
  return e;
}

function fmt(v, digits = 3) {
  if (v == null || !Number.isFinite(v)) return '--';
  const a = Math.abs(v);
  if (a < 1e-9) return '0';
  if (a < 1e-3 || a >= 1e5) return v.toExponential(2);
  return Number(v.toFixed(digits)).toString();
}

/**
 * Builds the plots into `container`. `onPick(k)` is called when a step plot is clicked or dragged on.
 * Returns {setFrame(k), resize()}.
 */
export function createPlots(container, model, onPick) {
  const n = model.steps.length;
  const s = model.series;
  const plots = []; // {u, marker, steps}
  const stepPlots = [];
  // Timed plans plot against time: x of step k is xs[k].
  const xs = s.time || s.step;
  const xLabel = s.time ? 'time (s)' : 'step';
  const xRange = s.time ? [xs[0], Math.max(xs[n - 1], xs[0] + 1e-9)] : [0, Math.max(1, n - 1)];
  // The step nearest to x.
  function stepAt(x) {
    if (!s.time) return Math.round(x);
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (xs[mid] <= x) lo = mid;
      else hi = mid;
    }
    return Math.abs(xs[hi] - x) < Math.abs(x - xs[lo]) ? hi : lo;
  }
  let frame = 0;
  const stepped = uPlot.paths && uPlot.paths.stepped ? uPlot.paths.stepped({ align: 1 }) : undefined;

  function plotWidth() {
    return Math.max(200, Math.floor(container.clientWidth - 4));
  }

  function addPlot(title, note, series, data, opts = {}) {
    const box = el('section', 'dx-plot');
    box.appendChild(el('h3', 'dx-plot-title', title));
    if (note) box.appendChild(el('div', 'dx-plot-note', note));
    container.appendChild(box);
    const isStep = opts.steps !== false;
    const options = {
      width: plotWidth(),
      height: HEIGHT,
      scales: { x: { time: false, range: isStep ? xRange : undefined } },
      series: [{ label: opts.xLabel || xLabel, value: (u, v) => fmt(v, s.time && isStep ? 2 : 0) }, ...series.map((x) => Object.assign({ width: 1.5, value: (u, v) => fmt(v) }, x))],
      axes: [
        { label: opts.xLabel || xLabel, labelSize: 16, size: 34, font: '11px system-ui, sans-serif', labelFont: '11px system-ui, sans-serif' },
        { label: opts.yLabel || '', labelSize: 16, size: 52, font: '11px system-ui, sans-serif', labelFont: '11px system-ui, sans-serif' },
      ],
      cursor: { drag: { x: false, y: false, setScale: false }, sync: isStep ? { key: 'dexplan-steps' } : undefined, points: { size: 6 } },
      legend: { show: true, live: true },
      hooks: {
        // Keep the marker on the current step after every redraw (also the first one, which uPlot may defer).
        draw: [() => placeMarker(entry)],
        // Without the mouse over the plot, the legend shows the values at the current step (or the last sample).
        setLegend: [
          (u) => {
            if (u.legend.idx == null && u.data[0].length) u.setLegend({ idx: Math.min(isStep ? frame : u.data[0].length - 1, u.data[0].length - 1) }, false);
          },
        ],
      },
    };
    const entry = { u: null, marker: null, box, isStep };
    const u = new uPlot(options, data, box);
    entry.u = u;
    plots.push(entry);
    if (isStep) {
      const marker = el('div', 'dx-marker');
      u.over.appendChild(marker);
      entry.marker = marker;
      stepPlots.push(entry);
      // Click or drag on the plot to pick a step.
      let dragging = false;
      const pick = (e) => {
        const rect = u.over.getBoundingClientRect();
        const k = stepAt(u.posToVal(e.clientX - rect.left, 'x'));
        if (Number.isFinite(k)) onPick(Math.max(0, Math.min(n - 1, k)));
      };
      u.over.addEventListener('pointerdown', (e) => {
        if (e.button !== 0 || n === 0) return;
        dragging = true;
        try {
          u.over.setPointerCapture(e.pointerId);
        } catch (err) {
          // not an active pointer (e.g. a synthetic event): dragging then ends at the plot's edge
        }
        pick(e);
      });
      u.over.addEventListener('pointermove', (e) => dragging && pick(e));
      const stop = () => (dragging = false);
      u.over.addEventListener('pointerup', stop);
      u.over.addEventListener('pointercancel', stop);
      u.over.style.cursor = 'crosshair';
    }
    return entry;
  }

  if (n > 0) {
    addPlot(
      'Object position',
      null,
      [
        { label: 'x', stroke: '#d62728' },
        { label: 'y', stroke: '#2ca02c' },
        { label: 'z', stroke: '#1f77b4' },
      ],
      [xs, s.x, s.y, s.z],
      { yLabel: 'position' },
    );
    const rot = [{ label: 'from start', stroke: '#6a3d9a' }];
    const rotData = [xs, s.angleFromStart];
    if (model.goal) {
      rot.push({ label: 'to goal', stroke: COLORS.goal, dash: [5, 3] });
      rotData.push(s.angleToGoal);
    }
    addPlot('Object orientation: rotation angle (degrees)', null, rot, rotData, { yLabel: 'degrees' });
    addPlot(
      'Contacts',
      null,
      [
        { label: 'environment contacts', stroke: COLORS.envContact, paths: stepped },
        { label: 'fingers in contact', stroke: COLORS.fingers[0], paths: stepped },
        { label: 'relocating fingers', stroke: COLORS.relocating, paths: stepped },
      ],
      [xs, s.envContacts, s.fingersInContact, s.relocating],
      { yLabel: 'count' },
    );
    addPlot(
      'Contact force magnitudes',
      null,
      [
        { label: 'sum |env. forces|', stroke: COLORS.envForce },
        { label: 'sum |finger forces|', stroke: COLORS.fingers[1] },
      ],
      [xs, s.envForce, s.robotForce],
      { yLabel: 'force' },
    );
  }

  if (n === 0) {
    const box = el('section', 'dx-plot');
    box.appendChild(el('h3', 'dx-plot-title', 'Object and contacts over the steps'));
    box.appendChild(el('div', 'dx-plot-empty', 'The plan has no steps to plot.'));
    container.appendChild(box);
  }

  const rh = model.rewardHistory;
  if (rh) {
    addPlot(
      'Search reward per Level-1 iteration',
      null,
      [
        { label: 'reward', stroke: '#9aa3ad', width: 1, paths: () => null, points: { show: true, size: 4, stroke: '#6b7480', fill: '#6b7480' } },
        { label: 'best so far', stroke: '#d62728', width: 2, paths: stepped },
      ],
      [rh.iteration, rh.reward, rh.best],
      { steps: false, xLabel: 'iteration', yLabel: 'reward' },
    );
  } else {
    const box = el('section', 'dx-plot');
    box.appendChild(el('h3', 'dx-plot-title', 'Search reward per Level-1 iteration'));
    box.appendChild(el('div', 'dx-plot-empty', 'The plan has no reward history to plot (plan.search.reward_history is absent or empty).'));
    container.appendChild(box);
  }

  function placeMarker(p) {
    if (!p.u || !p.marker) return;
    const x = p.u.valToPos(n > 0 ? xs[Math.min(frame, n - 1)] : frame, 'x');
    p.marker.style.transform = `translateX(${Math.round(x)}px)`;
    p.marker.style.display = Number.isFinite(x) ? '' : 'none';
  }

  function placeMarkers() {
    for (const p of stepPlots) placeMarker(p);
  }

  function setFrame(k) {
    frame = k;
    placeMarkers();
    for (const p of stepPlots) if (p.u.cursor.idx == null) p.u.setLegend({ idx: frame }, false);
  }

  function resize() {
    const w = plotWidth();
    for (const p of plots) if (p.u.width !== w) p.u.setSize({ width: w, height: HEIGHT });
    placeMarkers();
  }

  return { setFrame, resize };
}
