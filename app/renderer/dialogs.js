'use strict';
// Modal dialogs on the page's one <dialog>: a title, a body, and buttons that resolve a promise.
// Escape or Cancel resolves null. Built from DOM nodes (never innerHTML), so file names and
// error messages are shown as text.

function element(doc, tag, props = {}, children = []) {
  const el = doc.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (key === 'text') el.textContent = value;
    else if (key === 'className') el.className = value;
    else if (key.startsWith('on')) el.addEventListener(key.slice(2), value);
    else el.setAttribute(key, value);
  }
  el.append(...children);
  return el;
}

function createDialogs(dialog, t) {
  const doc = dialog.ownerDocument;

  /** @returns {Promise<*>} the value of the button pressed, or null */
  function open({ title, body, buttons = [], focus, wide = false }) {
    return new Promise((resolve) => {
      const finish = (value) => {
        dialog.removeEventListener('cancel', onCancel);
        dialog.close();
        resolve(value);
      };
      const onCancel = (event) => {
        event.preventDefault();
        finish(null);
      };
      dialog.replaceChildren(
        element(doc, 'header', { id: 'dialog-title', text: title }),
        element(doc, 'div', { className: 'body' }, [body(finish)]),
        element(doc, 'footer', {}, [
          element(doc, 'button', { type: 'button', text: t('cancel'), onclick: () => finish(null) }),
          ...buttons.map((b) => element(doc, 'button', {
            type: 'button',
            text: b.label,
            className: b.primary ? 'primary' : '',
            // A button whose value() gives undefined keeps the dialog open (it showed why).
            onclick: () => {
              const value = b.value();
              if (value !== undefined) finish(value);
            },
          })),
        ]),
      );
      dialog.setAttribute('aria-labelledby', 'dialog-title');
      dialog.classList.toggle('wide', wide);
      dialog.addEventListener('cancel', onCancel);
      dialog.showModal();
      const target = focus ? dialog.querySelector(focus) : dialog.querySelector('.body button, .body input');
      if (target) target.focus();
    });
  }

  return {
    element: (...args) => element(doc, ...args),
    /** Any dialog: body(finish) builds its content; buttons [{label, primary?, value()}]. */
    open,
    /** A list of choices: [{label, detail?, value}] in sections [{heading?, items}]; `buttons` add others beside Cancel. */
    choose(title, sections, emptyText, buttons = []) {
      return open({
        title,
        buttons,
        body: (finish) => {
          const parts = sections.filter((s) => s.items.length > 0).map((s) => element(doc, 'section', {}, [
            ...(s.heading ? [element(doc, 'h3', { text: s.heading })] : []),
            element(doc, 'ul', { className: 'choice-list' }, s.items.map((item) => element(doc, 'li', {}, [
              element(doc, 'button', { type: 'button', onclick: () => finish(item.value) }, [
                element(doc, 'span', { text: item.label }),
                element(doc, 'span', { className: 'small', text: item.detail || '' }),
              ]),
            ]))),
          ]));
          return parts.length > 0 ? element(doc, 'div', {}, parts) : element(doc, 'p', { text: emptyText });
        },
      });
    },
    /**
     * A one-line text question; resolves the trimmed text or null. `others` are more buttons
     * [{label, value}] that resolve {choice: value, text} (e.g. "Download" beside Save).
     */
    ask(title, label, value, others = []) {
      let input;
      return open({
        title,
        body: (finish) => {
          input = element(doc, 'input', { type: 'text', id: 'dialog-input', 'aria-label': label, value });
          input.addEventListener('keydown', (e) => {
            if (e.key !== 'Enter' || !input.value.trim()) return;
            // Keep this Enter from also pressing the button that gets focus back.
            e.preventDefault();
            finish(input.value.trim());
          });
          return element(doc, 'label', {}, [element(doc, 'div', { text: label }), input]);
        },
        buttons: [
          ...others.map((b) => ({ label: b.label, value: () => ({ choice: b.value, text: input.value.trim() }) })),
          { label: t('ok'), primary: true, value: () => input.value.trim() || null },
        ],
        focus: '#dialog-input',
      });
    },
    confirm(title, text, okLabel) {
      return open({
        title,
        body: () => element(doc, 'p', { text }),
        buttons: [{ label: okLabel, primary: true, value: () => true }],
        focus: 'footer .primary',
      }).then((v) => v === true);
    },
    tell(title, text) {
      return open({ title, body: () => element(doc, 'p', { className: 'error-text', text }), focus: 'footer button' });
    },
    /** A grid of pickable tiles: [{label, value, draw(canvas), pressed}]. */
    pickTile(title, tiles) {
      return open({
        title,
        body: (finish) => element(doc, 'div', { className: 'arena-grid' }, tiles.map((tile) => {
          const canvas = element(doc, 'canvas', { width: '120', height: '120', 'aria-hidden': 'true' });
          tile.draw(canvas);
          return element(doc, 'button', {
            type: 'button', 'aria-pressed': String(Boolean(tile.pressed)), onclick: () => finish(tile.value),
          }, [canvas, element(doc, 'span', { text: tile.label })]);
        })),
      });
    },
  };
}

module.exports = { createDialogs };
