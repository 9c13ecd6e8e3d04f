// Interactive charts on uPlot (vendored, global `uPlot`): zoom by dragging across the plot or
// with the Zoom buttons (keyboard), values under the cursor in the legend, the numbers in a data
// table below each chart. Time axes are UTC.

import { h } from './dom.js';
import { num, utc } from './format.js';

export const PALETTE = ['#1f63b4', '#c2271f', '#25822f', '#7b4bb0', '#c56a00', '#10838f', '#8c564b', '#b0338a'];

const active = new Set();
const groups = new Map();

/** Destroy every chart (on leaving a page). */
export function disposeCharts() {
  for (const c of active) c.destroy();
  active.clear();
  groups.clear();
}

function lib() {
  if (!window.uPlot) throw new Error('the chart library (uPlot) did not load');
  return window.uPlot;
}

/** Merge series given on their own x grids into one sorted x with undefined where absent. */
export function joinSeries(parts) {
  const xs = new Set();
  for (const p of parts) for (const x of p.x) if (Number.isFinite(x)) xs.add(x);
  const x = [...xs].sort((a, b) => a - b);
  const index = new Map(x.map((v, i) => [v, i]));
  const ys = parts.map((p) => {
    const y = new Array(x.length).fill(undefined);
    p.x.forEach((xv, i) => {
      const v = p.y[i];
      if (index.has(xv) && v !== null && v !== undefined && Number.isFinite(v)) y[index.get(xv)] = v;
    });
    return y;
  });
  return { x, ys };
}

/**
 * A chart in `container`.
 * spec: {title, x: [...], series: [{label, y: [...], color, dash, points, line, stepped, fill, unit, digits}],
 *        xTime (default true), xLabel, yLabel, unit, digits, height, group (zoom/cursor sync key),
 *        yRange [min, max], yTicks [[value, text]...], bands [[start, end]...], bandColor,
 *        yLines [{y, label, color, dash}] (horizontal reference lines across the whole plot, kept
 *        inside the y range), fillBetween [{upper, lower, color}] (indices into series: the area
 *        between two series filled, e.g. a ±1σ band), tableRows (max rows in the data table)}
 */
export function chart(container, spec) {
  const uPlot = lib();
  const {
    title,
    x,
    series,
    xTime = true,
    xLabel = xTime ? 'Time (UTC)' : 'x',
    yLabel = '',
    unit = '',
    digits = 2,
    xDigits = 2,
    xUnit = '',
    height = 260,
    group,
    yRange,
    yTicks,
    bands,
    bandColor = 'rgba(60, 60, 110, 0.16)',
    markers = [],
    yLines = [],
    fillBetween = [],
    tableRows = 300,
    xRange,
  } = spec;
  const plotBox = h('div', { class: 'plot' });
  const toolbar = h('div', { class: 'chart-tools', role: 'group', 'aria-label': `${title}: zoom` });
  const figure = h('figure', { class: 'chart', 'aria-label': `Chart: ${title}` }, toolbar, plotBox);
  container.append(figure);

  const fmtX = (v) => (v === null || v === undefined ? '—' : xTime ? utc(v) : num(v, xDigits, xUnit));
  const data = [x, ...series.map((s) => s.y)];
  const finite = x.filter(Number.isFinite);
  let xMin = xRange ? xRange[0] : finite.length ? Math.min(...finite) : 0;
  let xMax = xRange ? xRange[1] : finite.length ? Math.max(...finite) : 1;
  if (xMin === xMax) {
    // One instant: a day around it (time) or ±1 (numbers).
    const pad = xTime ? 43200 : 1;
    xMin -= pad;
    xMax += pad;
  }
  const bandsHook = (u) => {
    if (!bands || !bands.length) return;
    const { ctx, bbox } = u;
    ctx.save();
    ctx.fillStyle = bandColor;
    for (const [s, e] of bands) {
      const l = Math.max(u.valToPos(s, 'x', true), bbox.left);
      const r = Math.min(u.valToPos(e, 'x', true), bbox.left + bbox.width);
      if (r > l) ctx.fillRect(l, bbox.top, r - l, bbox.height);
    }
    ctx.restore();
  };
  // Vertical lines at instants (e.g. now), labelled at the top of the plot.
  const markersHook = (u) => {
    if (!markers.length) return;
    const { ctx, bbox } = u;
    ctx.save();
    for (const m of markers) {
      const x = u.valToPos(m.x, 'x', true);
      if (x < bbox.left || x > bbox.left + bbox.width) continue;
      ctx.strokeStyle = m.color || '#16324f';
      ctx.lineWidth = 2 * (window.devicePixelRatio || 1);
      ctx.setLineDash([6, 4]);
      ctx.beginPath();
      ctx.moveTo(x, bbox.top);
      ctx.lineTo(x, bbox.top + bbox.height);
      ctx.stroke();
      if (m.label) {
        ctx.setLineDash([]);
        ctx.fillStyle = m.color || '#16324f';
        ctx.font = `${Math.round(11 * (window.devicePixelRatio || 1))}px system-ui, sans-serif`;
        ctx.fillText(m.label, x + 4, bbox.top + 12 * (window.devicePixelRatio || 1));
      }
    }
    ctx.restore();
  };
  // Horizontal reference lines (e.g. a model's value), labelled at the plot's left end.
  const yLinesHook = (u) => {
    if (!yLines.length) return;
    const { ctx, bbox } = u;
    const dpr = window.devicePixelRatio || 1;
    ctx.save();
    for (const l of yLines) {
      const y = u.valToPos(l.y, 'y', true);
      if (y < bbox.top || y > bbox.top + bbox.height) continue;
      ctx.strokeStyle = l.color || '#25822f';
      ctx.lineWidth = 1.5 * dpr;
      ctx.setLineDash((l.dash || [6, 4]).map((d) => d * dpr));
      ctx.beginPath();
      ctx.moveTo(bbox.left, y);
      ctx.lineTo(bbox.left + bbox.width, y);
      ctx.stroke();
      if (l.label) {
        ctx.setLineDash([]);
        ctx.textAlign = 'left';
        ctx.textBaseline = 'alphabetic';
        ctx.fillStyle = l.color || '#25822f';
        ctx.font = `${Math.round(11 * dpr)}px system-ui, sans-serif`;
        ctx.fillText(l.label, bbox.left + 4 * dpr, y - 4 * dpr);
      }
    }
    ctx.restore();
  };
  // The y range of the data widened to the reference lines (uPlot's own padding otherwise).
  const yLineValues = yLines.map((l) => l.y).filter(Number.isFinite);
  const yScale = yRange
    ? { range: yRange }
    : yLineValues.length
      ? { range: (u, min, max) => uPlot.rangeNum(Math.min(min ?? yLineValues[0], ...yLineValues), Math.max(max ?? yLineValues[0], ...yLineValues), 0.1, true) }
      : {};
  let syncing = false;
  let built = false;
  // How each series answers the cursor: measurements only where one was taken, steps hold until
  // their last value, lines show their nearest node while the cursor is inside their span.
  const kinds = series.map((s) => (s.stepped ? 'step' : s.points ? 'sample' : 'line'));
  const opts = {
    title,
    width: Math.max(320, container.clientWidth || 600),
    height,
    tzDate: (ts) => uPlot.tzDate(new Date(ts * 1e3), 'Etc/UTC'),
    // Room on the right for the last time label (centred on its tick, it would be clipped).
    padding: [12, xTime ? 56 : 24, 0, 0],
    scales: {
      x: { time: xTime },
      y: yScale,
    },
    bands: fillBetween.map((b) => ({ series: [b.upper + 1, b.lower + 1], fill: b.color || 'rgba(31, 99, 180, 0.12)' })),
    series: [
      { label: xLabel, value: (u, v) => fmtX(v) },
      ...series.map((s, i) => {
        const color = s.color || PALETTE[i % PALETTE.length];
        const d = s.digits ?? digits;
        const un = s.unit ?? unit;
        return clean({
          label: s.label,
          stroke: color,
          width: s.width ?? (s.line === false ? 0 : 2),
          dash: s.dash,
          fill: s.fill,
          spanGaps: true,
          paths: s.line === false ? () => null : s.stepped ? uPlot.paths.stepped({ align: 1 }) : undefined,
          points: s.points ? { show: true, size: s.pointSize || 7, fill: color, stroke: color } : { show: false },
          value: (u, v) => (v === null || v === undefined ? '—' : s.valueText ? s.valueText(v) : num(v, d, un)),
          ...(s.uplot || {}),
        });
      }),
    ],
    axes: [
      clean({
        label: xLabel,
        stroke: '#333',
        grid: { stroke: '#e3e3e3' },
        ticks: { stroke: '#ccc' },
        font: AXIS_FONT,
        // At least a label's width between ticks at every zoom: "2026-12-07" never runs into the next.
        space: xTime ? 104 : 64,
        incrs: xTime ? TIME_INCRS : undefined,
        size: xTime ? 58 : 44,
        values: xTime ? timeTicks : (u, splits) => splits.map((v) => num(v, xDigits > 2 ? 2 : xDigits)),
      }),
      clean({
        label: unit ? `${yLabel} [${unit}]` : yLabel,
        stroke: '#333',
        font: AXIS_FONT,
        // Wide enough for the widest tick label and the axis label beside it.
        size: yAxisSize,
        grid: { stroke: '#e3e3e3' },
        ticks: { stroke: '#ccc' },
        splits: yTicks ? () => yTicks.map((t) => t[0]) : undefined,
        values: yTicks
          ? (u, splits) => splits.map((v) => (yTicks.find((t) => t[0] === v) || [v, String(v)])[1])
          : undefined,
      }),
    ],
    cursor: clean({
      drag: { x: true, y: false, setScale: true },
      sync: group ? { key: group, setSeries: false } : undefined,
      points: { size: 8 },
      // Sparse series (measurements among plan nodes): each shows its value nearest the cursor
      // (a stepped series: the last value at or before it).
      dataIdx: (self, seriesIdx, hoveredIdx, cursorXVal) =>
        seriesIdx === 0 ? hoveredIdx : sampleIndex(self, seriesIdx, hoveredIdx, cursorXVal, kinds[seriesIdx - 1]),
    }),
    legend: { live: true },
    hooks: {
      drawClear: [bandsHook],
      draw: [yLinesHook, markersHook],
      setScale: [
        (u, key) => {
          if (key !== 'x' || !group || syncing || !built) return;
          for (const other of groups.get(group) || []) {
            if (other === u) continue;
            other._dfSync(u.scales.x.min, u.scales.x.max);
          }
        },
      ],
    },
  };
  const reset = () => u.setScale('x', { min: xMin, max: xMax });
  // Double-click resets to the chart's own full range (not uPlot's data extent).
  opts.cursor.bind = { dblclick: () => () => { reset(); return null; } };
  const u = new uPlot(opts, data, plotBox);
  reset();
  built = true;
  u._dfSync = (min, max) => {
    syncing = true;
    try {
      u.setScale('x', { min, max });
    } finally {
      syncing = false;
    }
  };
  if (group) {
    if (!groups.has(group)) groups.set(group, new Set());
    groups.get(group).add(u);
  }
  const zoom = (factor) => {
    const { min, max } = u.scales.x;
    const c = (min + max) / 2;
    const half = ((max - min) / 2) * factor;
    u.setScale('x', { min: c - half, max: c + half });
  };
  const pan = (frac) => {
    const { min, max } = u.scales.x;
    const d = (max - min) * frac;
    u.setScale('x', { min: min + d, max: max + d });
  };
  toolbar.append(
    h('span', { class: 'chart-hint' }, 'Drag across the plot to zoom; double-click to reset.'),
    h('button', { type: 'button', onclick: () => zoom(0.5), 'aria-label': `Zoom in: ${title}` }, 'Zoom in'),
    h('button', { type: 'button', onclick: () => zoom(2), 'aria-label': `Zoom out: ${title}` }, 'Zoom out'),
    h('button', { type: 'button', onclick: () => pan(-0.25), 'aria-label': `Pan left: ${title}` }, '◀'),
    h('button', { type: 'button', onclick: () => pan(0.25), 'aria-label': `Pan right: ${title}` }, '▶'),
    h('button', {
      type: 'button',
      onclick: reset,
      'aria-label': `Reset zoom: ${title}`,
    }, 'Reset')
  );
  figure.append(dataTable(title, x, series, fmtX, xLabel, { digits, unit, tableRows }));

  const ro = new ResizeObserver(() => {
    const w = Math.max(320, container.clientWidth);
    if (Math.abs(w - u.width) > 2) u.setSize({ width: w, height });
  });
  ro.observe(container);
  const handle = {
    u,
    destroy() {
      ro.disconnect();
      if (group && groups.has(group)) groups.get(group).delete(u);
      u.destroy();
    },
  };
  // For tests and for debugging in the console: the chart, and where its axis labels are.
  handle.geometry = () => geometry(u, xTime);
  figure.dfChart = handle;
  active.add(handle);
  return handle;
}

const AXIS_FONT = '12px system-ui, -apple-system, "Segoe UI", Roboto, "Noto Sans", "DejaVu Sans", sans-serif';

/** Tick spacings of a time axis [s]: seconds to a year, each a readable step. */
const TIME_INCRS = [
  1, 2, 5, 10, 15, 30,
  60, 120, 300, 600, 900, 1800,
  3600, 7200, 10800, 21600, 43200,
  86400, 2 * 86400, 7 * 86400, 14 * 86400,
  28 * 86400, 91 * 86400, 182 * 86400, 365 * 86400,
];

/**
 * UTC tick labels, ISO style, 24 h. Steps of a day or more: the full date "2026-12-07" at every
 * tick (months: "2026-12"); shorter steps: "HH:MM" with the date on a second line at the first
 * tick and wherever the date changes.
 */
export function timeTicks(u, splits, axisIdx, space, incr) {
  let lastDate = null;
  return splits.map((v) => {
    if (v === null || v === undefined) return '';
    const iso = new Date(v * 1000).toISOString();
    const date = iso.slice(0, 10);
    let text;
    if (incr >= 28 * 86400) text = iso.slice(0, 7);
    else if (incr >= 86400) text = date;
    else {
      const time = incr >= 60 ? iso.slice(11, 16) : iso.slice(11, 19);
      text = lastDate === date ? time : `${time}\n${date}`;
    }
    lastDate = date;
    return text;
  });
}

/**
 * Where the chart's labels are, in CSS px from the canvas's left edge: the x tick labels (centre,
 * widest line's width, text), the canvas width, the y axis's width and label, and the widest y tick
 * label.
 */
function geometry(u, xTime) {
  const ctx = u.ctx;
  ctx.save();
  ctx.font = AXIS_FONT;
  const width = (t) => Math.max(...String(t).split('\n').map((line) => ctx.measureText(line).width));
  const xAxis = u.axes[0];
  const yAxis = u.axes[1];
  const left = u.bbox.left / (window.devicePixelRatio || 1);
  const xTicks = (xAxis._splits || []).map((v, i) => ({
    value: v,
    x: left + u.valToPos(v, 'x'),
    text: String((xAxis._values || [])[i] ?? ''),
    width: width((xAxis._values || [])[i] ?? ''),
  })).filter((t) => t.text !== '');
  const yWidest = Math.max(0, ...(yAxis._values || []).map((t) => width(t ?? '')));
  const out = {
    xTime,
    canvasWidth: u.width,
    plotHeight: u.bbox.height / (window.devicePixelRatio || 1),
    xTicks,
    xIncr: xTicks.length > 1 ? xTicks[1].value - xTicks[0].value : null,
    yAxisSize: yAxis._size,
    yLabel: yAxis.label,
    yLabelWidth: width(yAxis.label || ''),
    yWidestTick: yWidest,
  };
  ctx.restore();
  return out;
}

/** The y axis's width [CSS px]: its widest tick label, the ticks, the rotated axis label. */
function yAxisSize(u, values) {
  if (!values || !values.length) return 56;
  const ctx = u.ctx;
  ctx.save();
  ctx.font = AXIS_FONT;
  const widest = Math.max(...values.map((v) => ctx.measureText(String(v ?? '')).width));
  ctx.restore();
  return Math.ceil(widest + 10 + 8 + 24);
}

/** How near [px] the cursor must be to a measurement for the legend to show it. */
const SNAP_PX = 8;

/**
 * The index of series `si` whose value the legend shows at the cursor, or null for none:
 * a sample (measurement) only within SNAP_PX of the cursor, never carried into days without one;
 * a step the last value at or before the cursor, inside the series' span; a line its nearest node
 * while the cursor lies between two of its nodes (or within SNAP_PX of its ends).
 */
function sampleIndex(u, si, idx, xVal, kind) {
  const ys = u.data[si];
  const xs = u.data[0];
  if (!ys || idx === null || idx === undefined || !Number.isFinite(xVal)) return null;
  const has = (i) => ys[i] !== undefined && ys[i] !== null;
  let before = null;
  for (let i = Math.min(idx, ys.length - 1); i >= 0; i--) {
    if (xs[i] <= xVal && has(i)) {
      before = i;
      break;
    }
  }
  let after = null;
  for (let i = Math.max(0, idx - 1); i < ys.length; i++) {
    if (xs[i] >= xVal && has(i)) {
      after = i;
      break;
    }
  }
  const px = (i) => Math.abs(u.valToPos(xs[i], 'x') - u.valToPos(xVal, 'x'));
  const near = (i) => i !== null && px(i) <= SNAP_PX;
  const nearer = (a, b) => (a === null ? b : b === null ? a : px(a) <= px(b) ? a : b);
  if (kind === 'step') return before !== null && (after !== null || near(before)) ? before : null;
  if (kind === 'line' && before !== null && after !== null) return nearer(before, after);
  const best = nearer(before, after);
  return near(best) ? best : null;
}

/** The object without its undefined values (uPlot's defaults are merged per key). */
function clean(o) {
  return Object.fromEntries(Object.entries(o).filter(([, v]) => v !== undefined));
}

function dataTable(title, x, series, fmtX, xLabel, { digits, unit, tableRows }) {
  const rows = [];
  for (let i = 0; i < x.length; i++) if (series.some((s) => s.y[i] !== undefined && s.y[i] !== null)) rows.push(i);
  const step = Math.max(1, Math.ceil(rows.length / tableRows));
  const shown = rows.filter((_, k) => k % step === 0);
  const details = h(
    'details',
    { class: 'data-table' },
    h('summary', {}, `Data table: ${title} (${rows.length} rows${step > 1 ? `, every ${step}th shown` : ''})`)
  );
  // Built on first open: large plans have thousands of nodes.
  details.addEventListener(
    'toggle',
    () => {
      if (!details.open || details.dataset.built) return;
      details.dataset.built = '1';
      details.append(
        h(
          'div',
          { class: 'table-wrap scroll' },
          h(
            'table',
            {},
            h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, xLabel), series.map((s) => h('th', { scope: 'col', class: 'num' }, `${s.label}${(s.unit ?? unit) ? ` [${s.unit ?? unit}]` : ''}`)))),
            h(
              'tbody',
              {},
              shown.map((i) =>
                h(
                  'tr',
                  {},
                  h('td', {}, fmtX(x[i])),
                  series.map((s) => {
                    const v = s.y[i];
                    return h('td', { class: 'num' }, v === undefined || v === null ? '' : s.valueText ? s.valueText(v) : num(v, s.digits ?? digits));
                  })
                )
              )
            )
          )
        )
      );
    }
  );
  return details;
}
