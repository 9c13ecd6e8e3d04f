// Tracking upload: paste or drop TLE / OMM / OEM / GPS text, see the per-record report
// (accepted, duplicate, rejected with the reason).

import { api } from '../api.js';
import { badge, busy, errorBox, field, h, replace, section, table } from '../dom.js';
import { utc } from '../format.js';
import { href } from '../routes.js';
import { guard, requireRole } from '../session.js';

const FORMATS = [
  ['', 'Detect from the text'],
  ['tle', 'TLE / 3LE (text)'],
  ['omm', 'CCSDS OMM, JSON'],
  ['omm-kvn', 'CCSDS OMM, KVN'],
  ['omm-xml', 'CCSDS OMM, XML'],
  ['oem', 'CCSDS OEM 2.0, KVN'],
  ['gps', 'GPS state vectors, JSON'],
];

const CONTENT_TYPES = {
  tle: 'text/plain',
  omm: 'application/json',
  'omm-kvn': 'application/x-ccsds-omm',
  'omm-xml': 'application/xml',
  oem: 'application/x-ccsds-oem',
  gps: 'application/json',
};

/** The format of pasted text, as the server would read it with a matching Content-Type. */
export function detectFormat(text) {
  const t = text.trim();
  if (t.startsWith('{') || t.startsWith('[')) return /MEAN_MOTION/i.test(t) ? 'omm' : 'gps';
  if (t.startsWith('<')) return 'omm-xml';
  if (/CCSDS_OEM_VERS/i.test(t)) return 'oem';
  if (/CCSDS_OMM_VERS/i.test(t)) return 'omm-kvn';
  return 'tle';
}

export async function render(root) {
  let satellites = [];
  const names = () => new Map(satellites.map((s) => [s.id, s.name]));
  const loadSats = async () => {
    satellites = await api('/api/v1/satellites').catch(() => satellites);
  };
  await loadSats();

  const text = h('textarea', {
    id: 'tracking-text',
    name: 'text',
    rows: 10,
    spellcheck: false,
    placeholder: 'ISS (ZARYA)\n1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537',
  });
  const format = h('select', { id: 'tracking-format', name: 'format' }, FORMATS.map(([v, l]) => h('option', { value: v }, l)));
  const source = h('input', { id: 'tracking-source', name: 'source', placeholder: 'e.g. space-track, ground station', maxlength: 64 });
  const file = h('input', { id: 'tracking-file', type: 'file', accept: '.tle,.txt,.3le,.json,.xml,.kvn,.oem,.omm,text/plain,application/json,application/xml' });
  const dropzone = h(
    'div',
    { class: 'dropzone', 'aria-hidden': 'true' },
    'Drop a file here, or paste into the box above.'
  );
  const submit = guard(h('button', { type: 'submit', class: 'primary' }, 'Upload'), 'uploading tracking data', 'operator');
  const report = h('div', { id: 'tracking-report', 'aria-live': 'polite' });

  const readFile = async (f) => {
    if (!f) return;
    if (f.size > 16 * 1024 * 1024) {
      replace(report, errorBox({ title: 'File too large', detail: `${f.name} is ${(f.size / 1048576).toFixed(1)} MiB; split it into smaller uploads.` }));
      return;
    }
    text.value = await f.text();
    replace(report, h('p', { role: 'status' }, `Loaded ${f.name} (${f.size} bytes). Press Upload to send it.`));
  };
  file.addEventListener('change', () => readFile(file.files[0]));
  for (const el of [dropzone, text]) {
    el.addEventListener('dragover', (e) => {
      e.preventDefault();
      dropzone.classList.add('over');
    });
    el.addEventListener('dragleave', () => dropzone.classList.remove('over'));
    el.addEventListener('drop', (e) => {
      e.preventDefault();
      dropzone.classList.remove('over');
      readFile(e.dataTransfer.files[0]);
    });
  }

  const form = h(
    'form',
    { class: 'stack', 'aria-describedby': 'tracking-help' },
    h('p', { id: 'tracking-help', class: 'hint' }, 'Records are matched to satellites by catalog number, then by name. One bad record never sinks the batch; re-posting the same record creates nothing (duplicate).'),
    field('Tracking data (TLE/3LE, OMM, OEM or GPS JSON)', text),
    dropzone,
    h('div', { class: 'row' }, field('Or choose a file', file), field('Format', format), field('Source label (optional)', source)),
    h('div', { class: 'row' }, submit)
  );
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    const body = text.value;
    if (!body.trim()) {
      replace(report, errorBox({ title: 'Nothing to upload', detail: 'Paste element sets into the box or choose a file first.', field: 'text' }));
      text.focus();
      return;
    }
    const chosen = format.value;
    const fmt = chosen || detectFormat(body);
    await busy(submit, async () => {
      submit.textContent = 'Uploading…';
      try {
        requireRole('uploading tracking data', 'operator');
        const r = await api('/api/v1/tracking', {
          method: 'POST',
          body,
          contentType: CONTENT_TYPES[fmt],
          query: { format: chosen || (fmt === 'gps' ? 'gps' : undefined), source: source.value.trim() || undefined },
        });
        await loadSats();
        showReport(report, r, names());
      } catch (err) {
        if (err.problem && err.problem.report) {
          // Nothing could be stored (422): the per-record report says why, record by record.
          showReport(report, err.problem.report, names());
          report.prepend(errorBox(err, 'Nothing in the upload was stored'));
        } else {
          replace(report, errorBox(err, 'The upload was refused'));
        }
      }
    });
  });

  root.append(section('Upload tracking data', form), section('Report', report));
  if (!satellites.length) {
    report.append(h('p', { class: 'note' }, 'No satellites exist yet: every record would be rejected. Create them on the Fleet page first.'));
  }
}

function showReport(box, r, names) {
  const kind = { accepted: 'ok', duplicate: 'neutral', rejected: 'bad' };
  const summary = h(
    'p',
    { class: 'summary', role: 'status', id: 'tracking-summary' },
    `Format ${r.format}: `,
    h('strong', { dataset: { count: 'accepted' } }, `${r.accepted} accepted`),
    ', ',
    h('strong', { dataset: { count: 'duplicate' } }, `${r.duplicate} duplicate`),
    ', ',
    h('strong', { dataset: { count: 'rejected' } }, `${r.rejected} rejected`),
    '.'
  );
  const reason = (rec) => {
    if (!rec.error) return '';
    const e = rec.error;
    const where = [e.line ? `line ${e.line}` : '', e.column ? `column ${e.column}` : ''].filter(Boolean).join(', ');
    return h('span', {}, e.message, where || e.field ? h('span', { class: 'muted' }, ` (${[where, e.field ? `field ${e.field}` : ''].filter(Boolean).join('; ')})`) : null);
  };
  replace(
    box,
    summary,
    table(
      [
        { label: '#', num: true, cell: (x) => String(x.index + 1) },
        { label: 'Line', num: true, cell: (x) => String(x.line) },
        { label: 'Status', cell: (x) => badge(x.status, kind[x.status] || 'neutral') },
        {
          label: 'Satellite',
          cell: (x) => (x.satellite_id ? h('a', { href: href('fleet') }, names.get(x.satellite_id) || `#${x.satellite_id}`) : '—'),
        },
        { label: 'Epoch (UTC)', cell: (x) => (x.epoch ? utc(x.epoch) : '—') },
        { label: 'Record', num: true, cell: (x) => (x.record_id ? `#${x.record_id}` : '—') },
        { label: 'Reason', cell: reason },
      ],
      r.records,
      { caption: 'One row per record, in the order of the upload' }
    )
  );
}
