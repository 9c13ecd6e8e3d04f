// Accounts (admins only): the people and service accounts, their roles and state; the bearer
// tokens, created (the secret shown once) and revoked.

import { api } from '../api.js';
import { badge, busy, errorBox, field, flash, h, replace, section, table } from '../dom.js';
import { utc } from '../format.js';
import { ROLES, guard, requireRole, session } from '../session.js';

const roleSelect = (id, value, { blank } = {}) =>
  h(
    'select',
    { id, name: id },
    blank ? h('option', { value: '' }, blank) : null,
    ROLES.map((r) => h('option', { value: r, selected: r === value }, r))
  );

export async function render(root) {
  if (!session() || session().role !== 'admin') {
    root.append(
      h('p', { class: 'note' }, `Signed in as ${session()?.name} (${session()?.role}): managing accounts and tokens needs the admin role.`)
    );
    return;
  }
  const accountsBox = h('div');
  const accountStatus = h('div', { 'aria-live': 'polite', id: 'account-status' });
  const tokensBox = h('div');
  const tokenStatus = h('div', { 'aria-live': 'polite', id: 'token-status' });

  // New account.
  const name = h('input', { id: 'account-name', name: 'account-name', autocomplete: 'off', spellcheck: 'false', maxlength: '64', required: true });
  const role = roleSelect('account-role', 'viewer');
  const password = h('input', { id: 'account-password', name: 'account-password', type: 'password', autocomplete: 'new-password' });
  const create = guard(h('button', { type: 'submit', class: 'primary' }, 'Create account'), 'creating an account', 'admin');
  const accountForm = h(
    'form',
    { id: 'account-form', class: 'row' },
    field('Account name', name),
    field('Role', role),
    field('Password (people; leave empty for a service account)', password),
    create
  );

  // New token.
  const tokenAccount = h('input', { id: 'token-account', name: 'token-account', autocomplete: 'off', spellcheck: 'false', maxlength: '64', required: true });
  const tokenRole = roleSelect('token-role', '', { blank: 'the account’s role' });
  const tokenName = h('input', { id: 'token-name', name: 'token-name', autocomplete: 'off', maxlength: '100' });
  const tokenDays = h('input', { id: 'token-days', name: 'token-days', type: 'number', min: '1', step: '1', placeholder: 'never' });
  const createToken = guard(h('button', { type: 'submit', class: 'primary' }, 'Create token'), 'creating a token', 'admin');
  const secretBox = h('div', { id: 'token-secret-box' });
  const tokenForm = h(
    'form',
    { id: 'token-form', class: 'row' },
    field('Account', tokenAccount),
    field('Role of a new service account', tokenRole),
    field('What the token is for', tokenName),
    field('Expires after [days]', tokenDays),
    createToken
  );

  root.append(
    section(
      'Accounts',
      h('p', { class: 'hint' }, 'People sign in with a password; service accounts use bearer tokens only. Roles: viewer (reads), operator (writes, plans, drafts command plans), approver (approves and exports command plans, never its own), admin (accounts and tokens). A disabled account’s sessions and tokens stop working.'),
      accountsBox,
      h('h3', {}, 'New account'),
      accountForm,
      accountStatus
    ),
    section(
      'Tokens',
      h('p', { class: 'hint' }, 'A bearer token acts as its account (Authorization: Bearer …). Its secret is shown once, when it is created; a token for a name without an account makes a service account with the role chosen.'),
      tokensBox,
      h('h3', {}, 'New token'),
      tokenForm,
      secretBox,
      tokenStatus
    )
  );

  const showAccounts = async () => {
    let rows;
    try {
      rows = await api('/api/v1/accounts');
    } catch (e) {
      replace(accountsBox, errorBox(e, 'The accounts could not be loaded'));
      return;
    }
    replace(
      accountsBox,
      table(
        [
          { label: 'Name', cell: (a) => h('strong', {}, a.name) },
          {
            label: 'Role',
            cell: (a) => {
              const sel = roleSelect(`account-${a.id}-role`, a.role);
              sel.setAttribute('aria-label', `Role of ${a.name}`);
              sel.addEventListener('change', async () => {
                try {
                  requireRole('changing a role', 'admin');
                  await api(`/api/v1/accounts/${a.id}`, { method: 'PATCH', json: { role: sel.value } });
                  await showAccounts();
                  flash(accountStatus, `${a.name} is now ${sel.value}.`);
                } catch (e) {
                  sel.value = a.role;
                  replace(accountStatus, errorBox(e, `The role of ${a.name} was not changed`));
                }
              });
              return sel;
            },
          },
          { label: 'Signs in with', cell: (a) => (a.has_password ? 'password' : 'tokens only (service)') },
          { label: 'State', cell: (a) => (a.disabled_at ? badge(`disabled ${utc(a.disabled_at)}`, 'bad') : badge('active', 'ok')) },
          { label: 'Created (UTC)', cell: (a) => `${utc(a.created_at)} by ${a.created_by}` },
          {
            label: 'Action',
            cell: (a) => {
              const self = a.name.toLowerCase() === session().name.toLowerCase();
              const b = h('button', { type: 'button', disabled: self, title: self ? 'You are signed in as this account: another admin disables it.' : null }, a.disabled_at ? `Enable ${a.name}` : `Disable ${a.name}`);
              b.addEventListener('click', () =>
                busy(b, async () => {
                  try {
                    await api(`/api/v1/accounts/${a.id}`, { method: 'PATCH', json: { disabled: !a.disabled_at } });
                    await showAccounts();
                    flash(accountStatus, `${a.name} ${a.disabled_at ? 'enabled' : 'disabled'}.`);
                  } catch (e) {
                    replace(accountStatus, errorBox(e, `${a.name} was not changed`));
                  }
                })
              );
              return b;
            },
          },
        ],
        rows,
        { caption: 'Accounts', empty: 'No accounts yet.' }
      )
    );
  };

  const showTokens = async () => {
    let rows;
    try {
      // The API lists by id; the table shows the newest first, as its caption says.
      rows = (await api('/api/v1/tokens')).reverse();
    } catch (e) {
      replace(tokensBox, errorBox(e, 'The tokens could not be loaded'));
      return;
    }
    replace(
      tokensBox,
      table(
        [
          { label: 'Token', cell: (t) => h('span', {}, h('code', {}, `${t.prefix}…`), ` #${t.id}`) },
          { label: 'Account', cell: (t) => `${t.account} (${t.role})` },
          { label: 'For', cell: (t) => t.name || '—' },
          { label: 'Created (UTC)', cell: (t) => `${utc(t.created_at)} by ${t.created_by}` },
          { label: 'Expires (UTC)', cell: (t) => (t.expires_at ? utc(t.expires_at) : 'never') },
          { label: 'Last used (UTC)', cell: (t) => (t.last_used_at ? utc(t.last_used_at) : 'never') },
          { label: 'State', cell: (t) => (t.revoked_at ? badge(`revoked by ${t.revoked_by || '—'}`, 'bad') : badge('active', 'ok')) },
          {
            label: 'Action',
            cell: (t) => {
              if (t.revoked_at) return '—';
              const b = h('button', { type: 'button' }, `Revoke token #${t.id}`);
              b.addEventListener('click', () =>
                busy(b, async () => {
                  try {
                    await api(`/api/v1/tokens/${t.id}/revoke`, { method: 'POST' });
                    await showTokens();
                    flash(tokenStatus, `Token #${t.id} of ${t.account} revoked: it no longer works.`);
                  } catch (e) {
                    replace(tokenStatus, errorBox(e, `Token #${t.id} was not revoked`));
                  }
                })
              );
              return b;
            },
          },
        ],
        rows,
        { caption: 'Bearer tokens, newest first', empty: 'No tokens yet.' }
      )
    );
  };

  accountForm.addEventListener('submit', (e) => {
    e.preventDefault();
    busy(create, async () => {
      replace(accountStatus);
      try {
        requireRole('creating an account', 'admin');
        const body = { name: name.value.trim(), role: role.value };
        if (password.value) body.password = password.value;
        const a = await api('/api/v1/accounts', { method: 'POST', json: body });
        name.value = '';
        password.value = '';
        await showAccounts();
        flash(accountStatus, `Account ${a.name} (${a.role}, ${a.has_password ? 'signs in with its password' : 'a service account: tokens only'}) created.`);
      } catch (err) {
        replace(accountStatus, errorBox(err, 'No account was created'));
      }
    });
  });

  tokenForm.addEventListener('submit', (e) => {
    e.preventDefault();
    busy(createToken, async () => {
      replace(tokenStatus);
      replace(secretBox);
      try {
        requireRole('creating a token', 'admin');
        const body = { account: tokenAccount.value.trim() };
        if (tokenRole.value) body.role = tokenRole.value;
        if (tokenName.value.trim()) body.name = tokenName.value.trim();
        if (tokenDays.value) body.expires_in_days = Number(tokenDays.value);
        const t = await api('/api/v1/tokens', { method: 'POST', json: body });
        const secret = h('input', { id: 'token-secret', name: 'token-secret', readonly: true, value: t.secret, spellcheck: 'false', autocomplete: 'off' });
        const copy = h('button', { type: 'button' }, 'Copy');
        copy.addEventListener('click', async () => {
          secret.select();
          try {
            await navigator.clipboard.writeText(t.secret);
            copy.textContent = 'Copied';
          } catch {
            // Without clipboard access the selected text is copied by hand.
            copy.textContent = 'Selected: copy it with Ctrl+C';
          }
        });
        replace(
          secretBox,
          h(
            'div',
            { class: 'flag flag-warn token-secret' },
            h('p', { role: 'status' }, h('strong', {}, `Token #${t.token.id} for ${t.token.account} (${t.token.role}) created. `), 'Copy its secret now: it is shown only this once and cannot be shown again.'),
            h('div', { class: 'row' }, field('Secret', secret), copy)
          )
        );
        secret.select();
        await Promise.all([showTokens(), showAccounts()]);
      } catch (err) {
        replace(tokenStatus, errorBox(err, 'No token was created'));
      }
    });
  });

  await Promise.all([showAccounts(), showTokens()]);
}
