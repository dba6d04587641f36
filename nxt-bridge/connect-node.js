'use strict';
// Finding and opening a brick from Node: by port, by Bluetooth address, or by brick name (the
// thesis's `connect <robot-name>`): list the candidate ports, ask each for GET DEVICE INFO, match.
const { createLink } = require('./link');
const { NxtLinkError } = require('./errors');
const { openSerialTransport, listSerialPorts } = require('./transports/serial-node');
const { listRegistered } = require('./emulator/registry-node');
const { deviceInfo } = require('./info');

/** Every port an NXT might answer on: emulators first, then the OS's serial ports. */
async function candidatePorts() {
  const emulators = listRegistered().map((e) => ({ path: e.path, kind: 'emulator' }));
  let serial = [];
  try {
    serial = (await listSerialPorts()).map((p) => ({ ...p, kind: 'serial' }));
  } catch {
    serial = []; // no udev: the emulators can still be found
  }
  const seen = new Set();
  return [...emulators, ...serial].filter((p) => !seen.has(p.path) && seen.add(p.path));
}

async function openLink(target, linkOptions) {
  if (target.address) {
    const { openBluetoothTransport } = require('./transports/bluetooth-node');
    return createLink(await openBluetoothTransport(target.address), linkOptions);
  }
  return createLink(await openSerialTransport(target.port), linkOptions);
}

/** Asks one port who it is; resolves {path, info} or {path, error}. */
async function probe(path, { timeoutMs = 1500 } = {}) {
  let link;
  try {
    // Asking who is there: a port that stays silent is simply not an NXT, no need to probe it twice.
    link = createLink(await openSerialTransport(path), { replyTimeoutMs: timeoutMs, probeSilence: false });
    return { path, info: await deviceInfo(link) };
  } catch (err) {
    return { path, error: err.message };
  } finally {
    if (link) await link.close('probe finished');
  }
}

/** Candidate ports with the names of the bricks that answer. */
async function listBricks(options) {
  const ports = await candidatePorts();
  const results = [];
  for (const p of ports) results.push({ ...p, ...(await probe(p.path, options)) });
  return results;
}

/**
 * Opens a link to a brick.
 * @param {{port?: string, name?: string, address?: string}} target
 * @param {object} [linkOptions] createLink options
 * @param {{probeTimeoutMs?: number}} [search] how long each port may take to say its name
 * @returns {Promise<{link, path}>}
 */
async function connect(target, linkOptions = {}, { probeTimeoutMs = 1500 } = {}) {
  if (target.port || target.address) return { link: await openLink(target, linkOptions), path: target.port || target.address };
  if (!target.name) throw new NxtLinkError('say which NXT: a port, a Bluetooth address or a brick name', 'NO_TARGET');
  const path = await findBrickPath(target.name, { probeTimeoutMs });
  return { link: await openLink({ port: path }, linkOptions), path };
}

/** The port on which the brick with this name answers GET DEVICE INFO. */
async function findBrickPath(name, { probeTimeoutMs = 1500 } = {}) {
  const bricks = await listBricks({ timeoutMs: probeTimeoutMs });
  const match = bricks.find((b) => b.info && b.info.name.toLowerCase() === name.toLowerCase());
  if (!match) {
    const seen = bricks.filter((b) => b.info).map((b) => `'${b.info.name}' on ${b.path}`);
    throw new NxtLinkError(`no NXT named '${name}' answered${seen.length ? ` (found ${seen.join(', ')})` : ' (no NXT answered on any port)'}`, 'NOT_FOUND');
  }
  return match.path;
}

module.exports = { connect, findBrickPath, listBricks, probe, candidatePorts };
