'use strict';
// The arena as a matter-js world: one static body per wall, obstacle and boundary side, and the
// robot as a circle of the profile's radius. The simulator's queries do not step the engine;
// they read the static bodies' vertices once (segmentsOf) into a faster structure.
const Matter = require('matter-js');

const BOUNDARY_THICKNESS_CM = 20;

function bodyOf(shape, label) {
  if (shape.shape === 'rect') {
    return Matter.Bodies.rectangle(shape.x + shape.w / 2, shape.y + shape.h / 2, shape.w, shape.h, { isStatic: true, label });
  }
  const vertices = shape.points.map(([x, y]) => ({ x, y }));
  // Body.create keeps the points in their order (a concave outline stays concave).
  return Matter.Body.create({ isStatic: true, label, vertices, position: Matter.Vertices.centre(vertices) });
}

/** Four slabs just outside the arena; their inner faces are the arena's edges. */
function boundaryShapes(arena) {
  const t = BOUNDARY_THICKNESS_CM;
  const { width: w, height: h } = arena;
  return [
    { shape: 'rect', x: -t, y: -t, w: w + 2 * t, h: t },
    { shape: 'rect', x: -t, y: h, w: w + 2 * t, h: t },
    { shape: 'rect', x: -t, y: 0, w: t, h },
    { shape: 'rect', x: w, y: 0, w: t, h },
  ];
}

/**
 * @returns {{engine, robot, statics: {body, visible}[]}} statics: the solid bodies; an open edge
 *   is solid (the robot stops there) but invisible to the ultrasonic sensor.
 */
function createMatterArena(arena, profile, start) {
  const engine = Matter.Engine.create({ gravity: { x: 0, y: 0 } });
  const statics = [
    ...arena.walls.map((s, i) => ({ body: bodyOf(s, `walls[${i}]`), visible: true })),
    ...arena.obstacles.map((s, i) => ({ body: bodyOf(s, `obstacles[${i}]`), visible: true })),
    ...boundaryShapes(arena).map((s, i) => ({ body: bodyOf(s, `boundary[${i}]`), visible: arena.boundary !== null })),
  ];
  const robot = Matter.Bodies.circle(start.x, start.y, profile.bodyRadiusCm, { label: 'robot', frictionAir: 0 });
  Matter.Composite.add(engine.world, [...statics.map((s) => s.body), robot]);
  return { engine, robot, statics };
}

/** The outline edges of the static bodies (all parts of compound bodies) as segments. */
function segmentsOf(statics) {
  const segments = [];
  for (const { body, visible } of statics) {
    const parts = body.parts.length > 1 ? body.parts.slice(1) : [body];
    for (const part of parts) {
      const v = part.vertices;
      for (let i = 0; i < v.length; i += 1) {
        const a = v[i];
        const b = v[(i + 1) % v.length];
        segments.push({ ax: a.x, ay: a.y, bx: b.x, by: b.y, visible });
      }
    }
  }
  return segments;
}

/** Puts the matter-js robot body where the simulated robot is (for views that show the engine). */
function placeRobot(robot, x, y, headingDeg) {
  Matter.Body.setPosition(robot, { x, y });
  Matter.Body.setAngle(robot, (-headingDeg * Math.PI) / 180);
}

module.exports = { createMatterArena, segmentsOf, placeRobot };
