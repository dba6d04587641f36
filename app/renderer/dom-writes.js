'use strict';
// Writes for the parts of the page redrawn every display frame (counters, run buttons, the
// arena's message): each changes the DOM only when the value does. Writing the same text or
// attribute again still makes the browser recompute styles and layout (and the accessibility
// tree), which at 60 frames a second costs more than drawing the arena.

/** A lone text child is rewritten in place: a new node would be styled and laid out as new too. */
function setText(element, text) {
  if (element.textContent === text) return;
  const only = element.firstChild;
  if (text !== '' && only && only === element.lastChild && only.nodeType === only.TEXT_NODE) only.data = text;
  else element.textContent = text;
}

function setAttribute(element, name, value) {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
}

function setProperty(element, name, value) {
  if (element[name] !== value) element[name] = value;
}

module.exports = { setText, setAttribute, setProperty };
