'use strict';
// The turn-by blocks' angle: a number field (type it) that also opens a dial (drag it).
// The dial starts at "straight ahead" and sweeps the way the robot will turn: clockwise
// under "turn right", anticlockwise under "turn left". Values snap to 5°, as the thesis's
// grammars use angles in steps of 5.
const FIELD_TYPE = 'field_turn_angle';
const SVG_NS = 'http://www.w3.org/2000/svg';
const SIZE = 140;
const RADIUS = 56;
const SNAP = 5;

function svg(tag, attributes, parent) {
  const element = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, String(value));
  if (parent) parent.appendChild(element);
  return element;
}

/** The point at `degrees` clockwise from straight up, on a circle of `r` around the dial centre. */
function pointAt(degrees, r) {
  const radians = (degrees * Math.PI) / 180;
  return [SIZE / 2 + r * Math.sin(radians), SIZE / 2 - r * Math.cos(radians)];
}

/** The snapped angle (0..360) a pointer at (x, y) in dial coordinates points to; `anticlockwise` for left turns. */
function angleAtPoint(x, y, anticlockwise) {
  const clockwise = (Math.atan2(x - SIZE / 2, SIZE / 2 - y) * 180) / Math.PI;
  const turn = ((anticlockwise ? -clockwise : clockwise) + 360) % 360;
  const snapped = Math.round(turn / SNAP) * SNAP;
  return snapped === 0 && turn > 180 ? 360 : snapped;
}

/** Registers the field with a Blockly instance (once). */
function defineAngleField(Blockly) {
  if (Blockly.registry.hasItem(Blockly.registry.Type.FIELD, FIELD_TYPE)) return;

  class FieldTurnAngle extends Blockly.FieldNumber {
    showEditor_(e, quietInput) {
      super.showEditor_(e, quietInput);
      const block = this.getSourceBlock();
      const parent = block && block.getParent();
      this.anticlockwise_ = Boolean(parent && /left/.test(parent.type));
      const dial = this.createDial_();
      Blockly.DropDownDiv.getContentDiv().appendChild(dial);
      if (block && block.style) Blockly.DropDownDiv.setColour(block.style.colourPrimary, block.style.colourTertiary);
      // The text input keeps the keyboard focus; the dial is an extra, pointer-only way in.
      Blockly.DropDownDiv.showPositionedByField(this, () => this.disposeDial_(), undefined, false);
      this.updateDial_();
    }

    createDial_() {
      const dial = svg('svg', { width: SIZE, height: SIZE, viewBox: `0 0 ${SIZE} ${SIZE}`, class: 'evobotAngleDial', 'aria-hidden': 'true' });
      svg('circle', { cx: SIZE / 2, cy: SIZE / 2, r: RADIUS, fill: '#ffffff', stroke: '#333333', 'stroke-width': 2 }, dial);
      for (let degrees = 0; degrees < 360; degrees += 15) {
        const [x1, y1] = pointAt(degrees, RADIUS - (degrees % 90 === 0 ? 10 : 5));
        const [x2, y2] = pointAt(degrees, RADIUS);
        svg('line', { x1, y1, x2, y2, stroke: '#333333', 'stroke-width': degrees % 90 === 0 ? 2 : 1 }, dial);
      }
      this.wedge_ = svg('path', { fill: 'rgba(76,151,255,0.45)', stroke: '#4c97ff', 'stroke-width': 1 }, dial);
      this.hand_ = svg('line', { x1: SIZE / 2, y1: SIZE / 2, stroke: '#1a4f9c', 'stroke-width': 4, 'stroke-linecap': 'round' }, dial);
      // The robot, seen from above, facing straight ahead.
      svg('path', { d: `M${SIZE / 2} ${SIZE / 2 - 12}l9 20h-18z`, fill: '#333333' }, dial);
      const onPointer = (event) => {
        if (event.type === 'pointermove' && !(event.buttons & 1)) return;
        const box = dial.getBoundingClientRect();
        const x = ((event.clientX - box.left) * SIZE) / box.width;
        const y = ((event.clientY - box.top) * SIZE) / box.height;
        this.setEditorValue_(angleAtPoint(x, y, this.anticlockwise_));
        event.preventDefault();
      };
      dial.addEventListener('pointerdown', onPointer);
      dial.addEventListener('pointermove', onPointer);
      this.dial_ = dial;
      return dial;
    }

    updateDial_() {
      if (!this.dial_) return;
      const value = Number(this.getValue()) || 0;
      const sweep = Math.min(Math.max(value, 0), 360);
      const signed = this.anticlockwise_ ? -sweep : sweep;
      const [hx, hy] = pointAt(signed, RADIUS - 4);
      this.hand_.setAttribute('x2', hx);
      this.hand_.setAttribute('y2', hy);
      const [sx, sy] = pointAt(0, RADIUS);
      const [ex, ey] = pointAt(signed === 360 || signed === -360 ? signed * 0.9999 : signed, RADIUS);
      const large = sweep > 180 ? 1 : 0;
      const direction = this.anticlockwise_ ? 0 : 1;
      this.wedge_.setAttribute('d', sweep === 0 ? '' : `M${SIZE / 2} ${SIZE / 2}L${sx} ${sy}A${RADIUS} ${RADIUS} 0 ${large} ${direction} ${ex} ${ey}z`);
    }

    doValueUpdate_(value) {
      super.doValueUpdate_(value);
      this.updateDial_();
    }

    disposeDial_() {
      this.dial_ = null;
      this.wedge_ = null;
      this.hand_ = null;
    }
  }

  Blockly.fieldRegistry.register(FIELD_TYPE, FieldTurnAngle);
}

module.exports = { defineAngleField, angleAtPoint, FIELD_TYPE, DIAL_SIZE: SIZE };
