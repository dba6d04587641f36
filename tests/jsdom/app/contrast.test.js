'use strict';
// The high-contrast toggle: a pressed/unpressed button that puts the class on the page and
// reports each press (the app then switches the blocks' theme and remembers the choice).
const { createContrastSwitch } = require('../../../app/renderer/contrast');

function mount(initial) {
  document.documentElement.className = '';
  document.body.innerHTML = '<button type="button" id="btn-contrast">High contrast</button>';
  const button = document.getElementById('btn-contrast');
  const onChange = jest.fn();
  const contrast = createContrastSwitch({ button, root: document.documentElement, initial, onChange });
  return { button, onChange, contrast };
}

test('starts as it was remembered, without reporting a change', () => {
  const { button, onChange, contrast } = mount(true);
  expect(button.getAttribute('aria-pressed')).toBe('true');
  expect(document.documentElement.classList.contains('high-contrast')).toBe(true);
  expect(contrast.on).toBe(true);
  expect(onChange).not.toHaveBeenCalled();
});

test('each press flips the pressed state and the page class, and reports the new state', () => {
  const { button, onChange, contrast } = mount(false);
  expect(button.getAttribute('aria-pressed')).toBe('false');
  expect(document.documentElement.classList.contains('high-contrast')).toBe(false);
  button.click();
  expect([button.getAttribute('aria-pressed'), document.documentElement.classList.contains('high-contrast'), contrast.on]).toEqual(['true', true, true]);
  button.click();
  expect([button.getAttribute('aria-pressed'), document.documentElement.classList.contains('high-contrast'), contrast.on]).toEqual(['false', false, false]);
  expect(onChange.mock.calls).toEqual([[true], [false]]);
});
