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
 *        tableRows (max rows in the data table)}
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
  let syncing = false;
  let built = false;
  const stepped = series.map((s) => !!s.stepped);
  const opts = {
    title,
    width: Math.max(320, container.clientWidth || 600),
    height,
    tzDate: (ts) => uPlot.tzDate(new Date(ts * 1e3), 'Etc/UTC'),
    scales: {
      x: { time: xTime },
      y: yRange ? { range: yRange } : {},
    },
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
      clean({ label: xLabel, stroke: '#333', grid: { stroke: '#e3e3e3' }, ticks: { stroke: '#ccc' },
        values: xTime ? timeTicks : (u, splits) => splits.map((v) => num(v, xDigits > 2 ? 2 : xDigits)) }),
      clean({
        label: unit ? `${yLabel} [${unit}]` : yLabel,
        stroke: '#333',
        size: 72,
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
      dataIdx: (self, seriesIdx, hoveredIdx, cursorXVal) => nearestIndex(self.data, seriesIdx, hoveredIdx, cursorXVal, stepped[seriesIdx - 1]),
    }),
    legend: { live: true },
    hooks: {
      drawClear: [bandsHook],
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
  active.add(handle);
  return handle;
}

/** UTC tick labels, ISO style, 24 h: dates as YYYY-MM-DD, times as HH:MM (the date below when it changes). */
function timeTicks(u, splits, axisIdx, space, incr) {
  let lastDate = null;
  return splits.map((v) => {
    if (v === null || v === undefined) return '';
    const iso = new Date(v * 1000).toISOString();
    const date = iso.slice(0, 10);
    let text;
    if (incr >= 28 * 86400) text = iso.slice(0, 7);
    else if (incr >= 86400) text = lastDate && lastDate.slice(0, 4) === date.slice(0, 4) ? date.slice(5) : date;
    else {
      const time = incr >= 60 ? iso.slice(11, 16) : iso.slice(11, 19);
      text = lastDate === date ? time : `${time}\n${date}`;
    }
    lastDate = date;
    return text;
  });
}

/** Index of the value of series `si` nearest to the cursor (or at/before it, for steps). */
function nearestIndex(data, si, idx, xVal, step) {
  const ys = data[si];
  const xs = data[0];
  if (!ys || idx === null || idx === undefined) return idx;
  if (step) {
    for (let i = Math.min(idx, ys.length - 1); i >= 0; i--) {
      if (xs[i] <= xVal && ys[i] !== undefined && ys[i] !== null) return i;
    }
    return idx;
  }
  if (ys[idx] !== undefined && ys[idx] !== null) return idx;
  let best = null;
  for (let d = 1; d < ys.length; d++) {
    const l = idx - d;
    const r = idx + d;
    if (l < 0 && r >= ys.length) break;
    if (l >= 0 && ys[l] !== undefined && ys[l] !== null) best = best === null || Math.abs(xs[l] - xVal) < Math.abs(xs[best] - xVal) ? l : best;
    if (r < ys.length && ys[r] !== undefined && ys[r] !== null) best = best === null || Math.abs(xs[r] - xVal) < Math.abs(xs[best] - xVal) ? r : best;
    if (best !== null) break;
  }
  return best === null ? idx : best;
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
