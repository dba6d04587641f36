'use strict';
// The high-contrast switch: one toggle button (aria-pressed) puts the `high-contrast` class on
// the page (styles.css) and tells the caller, which switches the blocks' theme and remembers it.

/**
 * @param {{button: HTMLButtonElement, root: HTMLElement, initial: boolean, onChange: (on: boolean) => void}} options
 *   root carries the class (the <html> element); onChange runs after each press, not for `initial`.
 */
function createContrastSwitch({ button, root, initial, onChange }) {
  let on = false;
  function show(next) {
    on = next;
    button.setAttribute('aria-pressed', String(on));
    root.classList.toggle('high-contrast', on);
  }
  show(Boolean(initial));
  button.addEventListener('click', () => {
    show(!on);
    onChange(on);
  });
  return { get on() { return on; } };
}

module.exports = { createContrastSwitch };
