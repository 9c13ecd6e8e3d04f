// What the Formation and Plan pages share: the formation picker and the times of a plan's nodes.

import { api } from './api.js';
import { field, h } from './dom.js';
import { toSeconds } from './format.js';
import { href } from './routes.js';

/**
 * Pick a formation: a labelled select that navigates to `page` with the chosen id in `key`.
 * Resolves {formations, formation}, or null (with a note) when there are none.
 */
export async function formationPicker(root, params, page, key = 'id') {
  const formations = await api('/api/v1/formations');
  if (!formations.length) {
    root.append(
      h('p', { class: 'empty', id: 'no-formations' }, 'No formations yet: create one with the ', h('a', { href: href('fleet') }, 'New formation form on the Fleet page'), page === 'formation' ? ' or below.' : '.')
    );
    return null;
  }
  const wanted = Number(params[key]);
  const chosen = formations.find((f) => f.id === wanted) || formations[0];
  const select = h(
    'select',
    { id: `${page}-formation`, name: 'formation' },
    formations.map((f) => h('option', { value: String(f.id), selected: f.id === chosen.id }, `${f.name} (#${f.id})`))
  );
  select.addEventListener('change', () => {
    location.hash = href(page, { [key]: select.value });
  });
  root.append(h('div', { class: 'row picker' }, field('Formation', select)));
  return { formations, formation: chosen };
}

/** Times [s since the Unix epoch] of a plan's nodes. */
export function nodeTimes(plan) {
  const t0 = toSeconds(plan.epoch);
  const T = plan.result.period_s;
  return plan.result.node_orbits.map((k) => t0 + k * T);
}
