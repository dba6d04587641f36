'use strict';
// The Loader module of firmware 1.29 (c_loader.c over d_loader.c): the user flash as files.
//
// What it reproduces: up to 16 handles; names of at most 19 characters compared without case (the
// loader upper-cases both sides), kept as written; a file appears only when completely written;
// FIND FIRST/NEXT with `*.*`, `name.*`, `*.ext`, `name.ext`: FIND NEXT past the last match keeps
// the handle open (the client closes it), only a FIND FIRST that matches nothing closes its
// handle; failure replies carry the handle; READ answers the count asked, zero-padded at the end.
// Every operation answers {status, ...reply fields}. The module search (FIND FIRST/NEXT MODULE)
// lives in firmware.js: it lists firmware modules, not files.
const { Status: S, Limits } = require('../constants');

const USER_FLASH_BYTES = 0x13fe00 - 0x122100; // the 1.29 build's user flash window (§3.1)
const key = (name) => name.toUpperCase();

function matches(pattern, name) {
  const [pBase, pExt = ''] = key(pattern).split('.');
  const [nBase, nExt = ''] = key(name).split('.');
  return (pBase === '*' || pBase === nBase) && (pExt === '*' || pExt === nExt);
}

function createFileStore() {
  const files = new Map(); // upper-cased name → {name, data}
  const handles = new Map(); // handle → {kind:'read'|'write'|'find', ...}

  const used = () => Array.from(files.values()).reduce((n, f) => n + f.data.length, 0);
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
    if (files.has(key(fileName))) return { status: S.FILE_EXISTS };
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
    const file = files.get(key(fileName));
    if (!file) return { status: S.FILE_NOT_FOUND };
    const handle = allocate({ kind: 'read', file, offset: 0 });
    return handle < 0 ? { status: S.NO_MORE_HANDLES } : { status: S.SUCCESS, handle, fileSize: file.data.length };
  }

  /** READ: the reply echoes the count asked; `data` is that long, zero-padded past the end. */
  function read(handle, count) {
    const h = handles.get(handle);
    if (!h || h.kind !== 'read') return { status: S.ILLEGAL_HANDLE, handle, count, data: new Uint8Array(count) };
    const chunk = h.file.data.subarray(h.offset, h.offset + count);
    h.offset += chunk.length;
    const data = new Uint8Array(count);
    data.set(chunk);
    return { status: chunk.length < count ? S.END_OF_FILE : S.SUCCESS, handle, count, data };
  }

  function close(handle) {
    const h = handles.get(handle);
    if (!h) return { status: S.HANDLE_ALREADY_CLOSED, handle };
    handles.delete(handle);
    if (h.kind === 'write' && h.written === h.data.length && !h.overrun) files.set(key(h.fileName), { name: h.fileName, data: h.data });
    return { status: S.SUCCESS, handle };
  }

  function remove(fileName) {
    if (!files.delete(key(fileName))) return { status: S.FILE_NOT_FOUND, fileName };
    return { status: S.SUCCESS, fileName };
  }

  function found(handle, h) {
    const file = h.matches[h.next];
    if (!file) return { status: S.FILE_NOT_FOUND, handle }; // no more: the handle stays open
    h.next += 1;
    return { status: S.SUCCESS, handle, fileName: file.name, fileSize: file.data.length };
  }

  function findFirst(pattern) {
    const matching = Array.from(files.values()).filter((f) => matches(pattern, f.name)).sort((a, b) => (key(a.name) < key(b.name) ? -1 : 1));
    const entry = { kind: 'find', matches: matching, next: 0 };
    const handle = allocate(entry);
    if (handle < 0) return { status: S.NO_MORE_HANDLES };
    if (matching.length === 0) {
      handles.delete(handle); // nothing matches: the firmware closes the handle it opened
      return { status: S.FILE_NOT_FOUND, handle };
    }
    return found(handle, entry);
  }

  function findNext(handle) {
    const h = handles.get(handle);
    if (!h || h.kind !== 'find') return { status: S.ILLEGAL_HANDLE, handle };
    return found(handle, h);
  }

  return {
    openWrite, write, openRead, read, close, remove, findFirst, findNext,
    has: (name) => files.has(key(name)),
    /** A file's bytes (the program a STARTPROGRAM or a VM runs), or null. */
    contents: (name) => (files.has(key(name)) ? files.get(key(name)).data : null),
    freeBytes: () => USER_FLASH_BYTES - used(),
    deleteAll: () => { files.clear(); handles.clear(); },
  };
}

module.exports = { createFileStore, USER_FLASH_BYTES };
