// Your password: anyone signed in with a password changes it here (the current one asked again).
// The server then ends every session of the account, this one included, so the page says so and
// offers signing in again with the new one.

import { api } from '../api.js';
import { busy, errorBox, field, fieldError, h, replace, section } from '../dom.js';
import { session, signOut } from '../session.js';

export async function render(root) {
  const current = h('input', { id: 'password-current', name: 'current_password', type: 'password', autocomplete: 'current-password', required: true });
  const fresh = h('input', { id: 'password-new', name: 'new_password', type: 'password', autocomplete: 'new-password', required: true, minlength: '12' });
  const again = h('input', { id: 'password-again', name: 'new_password_again', type: 'password', autocomplete: 'new-password', required: true });
  const submit = h('button', { type: 'submit', class: 'primary' }, 'Change password');
  const status = h('div', { 'aria-live': 'polite', id: 'password-status' });
  const form = h(
    'form',
    { id: 'password-form', novalidate: true },
    field('Current password', current),
    field('New password', fresh, 'At least 12 characters, printable; every session of the account ends, this one too.'),
    field('New password again', again),
    h('div', { class: 'row' }, submit),
    status
  );
  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    busy(submit, async () => {
      replace(status);
      if (fresh.value !== again.value) {
        fieldError({ new_password: again }, { field: 'new_password', detail: 'The two new passwords differ.' });
        return;
      }
      try {
        await api('/api/v1/session/password', { method: 'POST', json: { current_password: current.value, new_password: fresh.value } });
      } catch (e) {
        if (!fieldError({ current_password: current, new_password: fresh }, e)) replace(status, errorBox(e, 'The password was not changed'));
        return;
      }
      current.value = fresh.value = again.value = '';
      const signInAgain = h('button', { type: 'button', class: 'primary' }, 'Sign in again');
      // The server ended this session with the others: signing out here only clears the page.
      signInAgain.addEventListener('click', () => signOut().catch(() => {}));
      replace(
        root,
        h('p', { role: 'status', class: 'ok-text flash', id: 'password-changed' }, `The password of ${session()?.name} is changed and its sessions have ended. Sign in again with the new password.`),
        signInAgain
      );
    });
  });
  root.append(section(`Password of ${session()?.name}`, form));
}
