'use strict';
// The brick's user flash as the loader module presents it (§3, §3.1): up to 16 handles, files
// committed only when completely written, FIND FIRST/NEXT with `*.*`, `name.*`, `*.ext`, `name.ext`.
// Every operation answers {status, ...reply fields}.
const { Status: S, Limits } = require('../constants');

const USER_FLASH_BYTES = 0x13fe00 - 0x122100; // the 1.29 build's user flash window (§3.1)

function matches(pattern, name) {
  const [pBase, pExt = ''] = pattern.toLowerCase().split('.');
  const [nBase, nExt = ''] = name.toLowerCase().split('.');
  return (pBase === '*' || pBase === nBase) && (pExt === '*' || pExt === nExt);
}

function createFileStore() {
  const files = new Map(); // name → Uint8Array
  const handles = new Map(); // handle → {kind:'read'|'write'|'find', ...}

  const used = () => Array.from(files.values()).reduce((n, f) => n + f.length, 0);
  const validName = (name) => name.length > 0 && name.length <= Limits.FILE_NAME_FIELD - 1;

  function allocate(entry) {
    for (let h = 0; h < Limits.MAX_FILE_HANDLES; h++) {
      if (!handles.has(h)) {
        handles.set(h, entry);
        return h;
      }
    }
    return -1;
  }

  function openWrite(fileName, fileSize) {
    if (!validName(fileName)) return { status: S.ILLEGAL_FILE_NAME };
    if (files.has(fileName)) return { status: S.FILE_EXISTS };
    if (fileSize > USER_FLASH_BYTES - used()) return { status: S.NO_SPACE };
    const handle = allocate({ kind: 'write', fileName, data: new Uint8Array(fileSize), written: 0, overrun: false });
    return handle < 0 ? { status: S.NO_MORE_HANDLES } : { status: S.SUCCESS, handle };
  }

  function write(handle, data) {
    const h = handles.get(handle);
    if (!h || h.kind !== 'write') return { status: S.ILLEGAL_HANDLE, handle };
    const room = h.data.length - h.written;
    const count = Math.min(room, data.length);
    h.data.set(data.subarray(0, count), h.written);
    h.written += count;
    if (count < data.length) {
      h.overrun = true; // past the declared size: the file is discarded at CLOSE
      return { status: S.EOF_EXPECTED, handle, count };
    }
    return { status: S.SUCCESS, handle, count };
  }

  function openRead(fileName) {
    if (!files.has(fileName)) return { status: S.FILE_NOT_FOUND };
    const handle = allocate({ kind: 'read', fileName, offset: 0 });
    return handle < 0 ? { status: S.NO_MORE_HANDLES } : { status: S.SUCCESS, handle, fileSize: files.get(fileName).length };
  }

  function read(handle, count) {
    const h = handles.get(handle);
    if (!h || h.kind !== 'read') return { status: S.ILLEGAL_HANDLE, handle, count };
    const file = files.get(h.fileName);
    const chunk = file.subarray(h.offset, h.offset + count);
    h.offset += chunk.length;
    const data = new Uint8Array(count); // the reply echoes the requested count, zero-padded at EOF
    data.set(chunk);
    return { status: chunk.length < count ? S.END_OF_FILE : S.SUCCESS, handle, count, data };
  }

  function close(handle) {
    const h = handles.get(handle);
    if (!h) return { status: S.HANDLE_ALREADY_CLOSED, handle };
    handles.delete(handle);
    if (h.kind === 'write' && h.written === h.data.length && !h.overrun) files.set(h.fileName, h.data);
    return { status: S.SUCCESS, handle };
  }

  function remove(fileName) {
    if (!files.has(fileName)) return { status: S.FILE_NOT_FOUND, fileName };
    files.delete(fileName);
    return { status: S.SUCCESS, fileName };
  }

  function found(handle, h) {
    const name = h.names[h.next++];
    if (name === undefined) {
      handles.delete(handle); // the firmware closes the handle when nothing (more) matches
      return { status: S.FILE_NOT_FOUND };
    }
    return { status: S.SUCCESS, handle, fileName: name, fileSize: files.get(name).length };
  }

  function findFirst(pattern) {
    const names = Array.from(files.keys()).filter((n) => matches(pattern, n)).sort();
    if (names.length === 0) return { status: S.FILE_NOT_FOUND };
    const entry = { kind: 'find', names, next: 0 };
    const handle = allocate(entry);
    return handle < 0 ? { status: S.NO_MORE_HANDLES } : found(handle, entry);
  }

  function findNext(handle) {
    const h = handles.get(handle);
    if (!h || h.kind !== 'find') return { status: S.ILLEGAL_HANDLE };
    return found(handle, h);
  }

  return {
    openWrite, write, openRead, read, close, remove, findFirst, findNext,
    has: (name) => files.has(name),
    freeBytes: () => USER_FLASH_BYTES - used(),
    deleteAll: () => { files.clear(); handles.clear(); },
  };
}

module.exports = { createFileStore, USER_FLASH_BYTES };
