// What the Formation and Plan pages share: the formation picker and the times of a plan's nodes.

import { api } from './api.js';
import { errorBox, field, h } from './dom.js';
import { toSeconds } from './format.js';
import { href } from './routes.js';

/**
 * Pick a formation: a labelled select that navigates to `page` with the chosen id in `key`.
 * Resolves {formations, formation}, or null (with a note) when there are none; `formation` is
 * null (with the error shown) when the address names no formation.
 */
export async function formationPicker(root, params, page, key = 'id') {
  const formations = await api('/api/v1/formations');
  if (!formations.length) {
    root.append(
      h('p', { class: 'empty', id: 'no-formations' }, 'No formations yet: create one with the ', h('a', { href: href('fleet') }, 'New formation form on the Fleet page'), page === 'formation' ? ' or below.' : '.')
    );
    return null;
  }
  // No id: the first formation. An id that names none: said so, never another formation's page.
  const asked = params[key] === undefined || params[key] === '' ? null : String(params[key]);
  const wanted = asked === null ? formations[0].id : /^[1-9][0-9]*$/.test(asked) ? Number(asked) : NaN;
  const chosen = formations.find((f) => f.id === wanted) || null;
  const select = h(
    'select',
    { id: `${page}-formation`, name: 'formation' },
    chosen ? null : h('option', { value: '', selected: true, disabled: true }, 'Choose a formation'),
    formations.map((f) => h('option', { value: String(f.id), selected: !!chosen && f.id === chosen.id }, `${f.name} (#${f.id})`))
  );
  select.addEventListener('change', () => {
    location.hash = href(page, { [key]: select.value });
  });
  root.append(h('div', { class: 'row picker' }, field('Formation', select)));
  if (!chosen) {
    root.append(
      errorBox(
        {
          title: Number.isNaN(wanted) ? 'Not a formation id' : 'No such formation',
          detail: Number.isNaN(wanted)
            ? `“${asked}” in the address is not a formation id (a whole number such as 1). Choose a formation above.`
            : `There is no formation #${wanted}: it may have been deleted. Choose a formation above.`,
        },
        'Formation'
      ),
      h('p', { id: 'unknown-formation' }, h('a', { href: href('fleet') }, 'Back to the Fleet page'))
    );
    return { formations, formation: null };
  }
  return { formations, formation: chosen };
}

/** Times [s since the Unix epoch] of a plan's nodes. */
export function nodeTimes(plan) {
  const t0 = toSeconds(plan.epoch);
  const T = plan.result.period_s;
  return plan.result.node_orbits.map((k) => t0 + k * T);
}
