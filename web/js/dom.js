// Tiny DOM helpers: elements are built with h(), never from HTML strings (names and messages from
// the server are text, not markup).

/**
 * h('div', {class: 'x', onclick: fn}, 'text', child, [more]) → element.
 * Attribute values null/undefined/false are left out; true sets an empty attribute.
 */
export function h(tag, attrs, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k.startsWith('on') && typeof v === 'function') {
      el.addEventListener(k.slice(2), v);
    } else if (k === 'dataset') {
      Object.assign(el.dataset, v);
    } else if (k in el && typeof v !== 'string' && k !== 'list') {
      el[k] = v;
    } else {
      el.setAttribute(k, v === true ? '' : String(v));
    }
  }
  append(el, children);
  return el;
}

function append(el, children) {
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    if (Array.isArray(c)) append(el, c);
    else el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
}

/** Replace an element's children. */
export function replace(el, ...children) {
  el.replaceChildren();
  append(el, children);
  return el;
}

/** A table: columns [{label, cell: row => node|string, class?, num?}], rows. */
export function table(columns, rows, { caption, empty = 'Nothing to show.', className } = {}) {
  if (!rows.length) return h('p', { class: 'empty' }, empty);
  return h(
    'div',
    { class: 'table-wrap' },
    h(
      'table',
      { class: className },
      caption ? h('caption', {}, caption) : null,
      h('thead', {}, h('tr', {}, columns.map((c) => h('th', { scope: 'col', class: c.num ? 'num' : null }, c.label)))),
      h(
        'tbody',
        {},
        rows.map((r) =>
          h(
            'tr',
            { class: columns.rowClass ? columns.rowClass(r) : null },
            columns.map((c) => h('td', { class: [c.num ? 'num' : '', c.class || ''].join(' ').trim() || null }, c.cell(r)))
          )
        )
      )
    )
  );
}

/** A definition list of [term, value] pairs. */
export function facts(pairs) {
  return h(
    'dl',
    { class: 'facts' },
    pairs.filter(Boolean).map(([k, v]) => h('div', {}, h('dt', {}, k), h('dd', {}, v)))
  );
}

/** A labelled form control: returns the wrapper; the control gets id. */
export function field(label, control, hint) {
  const id = control.id || `f-${Math.random().toString(36).slice(2, 9)}`;
  control.id = id;
  const hintEl = hint ? h('span', { class: 'hint', id: `${id}-hint` }, hint) : null;
  if (hintEl) control.setAttribute('aria-describedby', hintEl.id);
  return h('div', { class: 'field' }, h('label', { for: id }, label), control, hintEl);
}

/** A section with a heading. */
export function section(title, ...children) {
  const id = `s-${title.toLowerCase().replace(/[^a-z0-9]+/g, '-')}`;
  return h('section', { class: 'card', 'aria-labelledby': id }, h('h2', { id }, title), ...children);
}

/** A status badge. */
export function badge(text, kind = 'neutral', title) {
  return h('span', { class: `badge badge-${kind}`, title }, text);
}

/** An error in words: title, detail, the offending field. Never a blank page. */
export function errorBox(err, context) {
  const title = err && err.title ? err.title : 'Something went wrong';
  const detail = err && (err.detail || (!err.title && err.message)) ? err.detail || err.message : '';
  return h(
    'div',
    { class: 'error', role: 'alert' },
    h('strong', {}, context ? `${context}: ${title}` : title),
    detail ? h('p', {}, detail) : null,
    err && err.field ? h('p', { class: 'error-field' }, 'Field: ', h('code', {}, err.field)) : null,
    err && err.status ? h('p', { class: 'error-status' }, `HTTP ${err.status}${err.path ? ` from ${err.path}` : ''}`) : null
  );
}

/** A success message in `box` (role status); the next action anywhere on the page clears it. */
export function flash(box, ...message) {
  return replace(box, h('p', { role: 'status', class: 'ok-text flash' }, ...message));
}

/** Remove every success message (called when an action starts: old news must not linger). */
export function clearFlashes() {
  for (const el of document.querySelectorAll('.flash')) el.remove();
}

/**
 * A form's server-side problems next to their inputs: `controls` maps a problem `field` (e.g.
 * "area_high_m2", "members[0].l") to its input. Returns whether the field had an input.
 */
export function fieldError(controls, err) {
  clearFieldErrors(controls);
  const el = err && err.field ? controls[err.field] : null;
  if (!el) return false;
  el.setAttribute('aria-invalid', 'true');
  el.closest('details')?.setAttribute('open', '');
  const msg = h('span', { class: 'field-error', role: 'alert', id: `${el.id}-error` }, err.detail || err.title);
  el.setAttribute('aria-errormessage', msg.id);
  (el.closest('.field') || el.parentElement).append(msg);
  el.focus();
  return true;
}

/** Clear what fieldError showed. */
export function clearFieldErrors(controls) {
  for (const el of Object.values(controls)) {
    if (!el) continue;
    el.removeAttribute('aria-invalid');
    el.removeAttribute('aria-errormessage');
    (el.closest('.field') || el.parentElement)?.querySelectorAll('.field-error').forEach((e) => e.remove());
  }
}

/** A busy button: disables it while the promise runs; earlier success messages are cleared. */
export async function busy(button, fn) {
  const label = button.textContent;
  clearFlashes();
  button.disabled = true;
  button.setAttribute('aria-busy', 'true');
  try {
    return await fn();
  } finally {
    button.disabled = false;
    button.removeAttribute('aria-busy');
    button.textContent = label;
  }
}
