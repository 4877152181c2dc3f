// What node-mavlink makes of MAVLink bytes, in the JSON-lines shape of
// interop_frame_dump (frame_dump.cpp), and the frame-by-frame comparison of
// the two. node-mavlink does the splitting, the CRC check (with its own
// CRC_EXTRA table), the field layout (its own generated definitions) and
// the signature check; this file only renames its fields to common.xml's
// names and writes floats as bit patterns, so equal means equal.
'use strict';

const path = require('path');

// node-mavlink is a test dependency that scripts/setup-deps installs
// (npm ci in tests/interop). Without it the test fails, loudly.
function loadNodeMavlink() {
  const dir = path.resolve(__dirname, '..');
  const install = `install it with scripts/setup-deps, or: npm ci --prefix ${dir}`;
  let lib;
  let installed;
  try {
    lib = require('node-mavlink');
    installed = require('node-mavlink/package.json').version;
  } catch (e) {
    console.error(`interop: cannot load node-mavlink (${e.code || e.message}) from ` +
                  `${dir}/node_modules.\ninterop: ${install}`);
    process.exit(2);
  }
  const pinned = require('../package-lock.json').packages['node_modules/node-mavlink'].version;
  if (installed !== pinned) {
    console.error(`interop: node-mavlink ${installed} is installed, the lockfile pins ${pinned}; ${install}`);
    process.exit(2);
  }
  return lib;
}

const mav = loadNodeMavlink();
const REGISTRY = Object.assign({}, mav.minimal.REGISTRY, mav.common.REGISTRY);

function f32Bits(value) {
  const b = Buffer.alloc(4);
  b.writeFloatLE(value, 0);
  return 'f32:' + b.readUInt32LE(0).toString(16).padStart(8, '0');
}

function normalise(value, type) {
  if (type === 'float') return f32Bits(value);
  if (type === 'uint8_t[]') return Buffer.from(value).toString('hex');
  if (typeof value === 'bigint') return value.toString();
  if (Array.isArray(value)) return value.map((v) => normalise(v, type.replace('[]', '')));
  return value;
}

function fieldsOf(packet, clazz) {
  const data = packet.protocol.data(packet.payload, clazz);
  const out = {};
  for (const field of clazz.FIELDS) out[field.source] = normalise(data[field.name], field.type);
  return out;
}

// One record, as interop_frame_dump writes one. `key` (a 32-byte Buffer) or
// null; `tMs` the tlog record's time in ms, or undefined.
function packetRecord(packet, key, tMs) {
  const h = packet.header;
  const clazz = REGISTRY[h.msgid];
  const rec = {
    seq: h.seq,
    sysid: h.sysid,
    compid: h.compid,
    msgid: h.msgid,
    name: clazz ? clazz.MSG_NAME : '?',
    len: h.payloadLength,
    incompat: h.incompatibilityFlags,
    compat: h.compatibilityFlags,
    crc: packet.crc,
    signed: packet.signature !== null,
  };
  if (packet.signature) {
    rec.link_id = packet.signature.linkId;
    rec.sig_ts = packet.signature.timestamp;
    rec.sig_ok = key !== null && packet.signature.matches(key);
  }
  if (tMs !== undefined) rec.t_ms = tMs;
  rec.fields = clazz ? fieldsOf(packet, clazz) : null;
  return rec;
}

// A live decoder: feed() it the bytes as they arrive (one datagram at a time);
// each packet node-mavlink finds goes to onPacket(packet, record).
class LiveDecoder {
  constructor(key, onPacket) {
    this.key = key;
    this.records = [];
    this.splitter = new mav.MavLinkPacketSplitter();
    this.parser = this.splitter.pipe(new mav.MavLinkPacketParser());
    this.parser.on('data', (packet) => {
      const rec = packetRecord(packet, this.key);
      this.records.push(rec);
      onPacket(packet, rec);
    });
  }
  // Stream piping is asynchronous: packets arrive on later ticks.
  feed(bytes) {
    this.splitter.write(bytes);
  }
  // No more bytes: resolves once every packet in flight has been handed on.
  finish() {
    const ended = new Promise((resolve) => this.parser.on('end', resolve));
    this.splitter.end();
    return ended;
  }
  stats() {
    return {
      valid: this.splitter.validPackages,
      crc_errors: this.splitter.invalidPackages,
      unknown: this.splitter.unknownPackagesCount,
    };
  }
}

// Every frame of a .tlog, through node-mavlink's own tlog splitter. The whole
// file goes in as one chunk: that splitter cuts the 8-byte time off before
// it knows the frame is complete, so a record cut by a chunk boundary would
// lose its frame (node-mavlink 2.3.0, MavLinkTLogPacketSplitter).
function decodeTlog(bytes, key) {
  return new Promise((resolve, reject) => {
    const splitter = new mav.MavLinkTLogPacketSplitter();
    const parser = splitter.pipe(new mav.MavLinkPacketParser());
    const records = [];
    parser.on('data', (packet) => {
      const t = packet.header.timestamp;
      records.push(packetRecord(packet, key, t === null ? undefined : Number(t)));
    });
    parser.on('end', () =>
      resolve({
        records,
        stats: {
          valid: splitter.validPackages,
          crc_errors: splitter.invalidPackages,
          unknown: splitter.unknownPackagesCount,
        },
      }));
    parser.on('error', reject);
    splitter.on('error', reject);
    splitter.end(bytes);
  });
}

// interop_frame_dump's output: { records, summary }.
function parseDump(text, source) {
  const records = [];
  let summary = null;
  text.split('\n').forEach((line, i) => {
    if (line === '') return;
    let obj;
    try {
      obj = JSON.parse(line);
    } catch (e) {
      throw new Error(`${source}:${i + 1}: not JSON (${e.message}): ${line.slice(0, 80)}`);
    }
    if (obj.summary) summary = obj.summary;
    else records.push(obj);
  });
  if (summary === null) throw new Error(`${source}: no summary line (the dump did not finish)`);
  return { records, summary };
}

function sameValue(a, b) {
  return JSON.stringify(a) === JSON.stringify(b);
}

// The differences between our frames and node-mavlink's, frame by frame:
// a list of { index, what, ours, theirs }. Missing frames on either side
// are differences too.
function compareRecords(ours, theirs) {
  const diffs = [];
  const n = Math.max(ours.length, theirs.length);
  for (let i = 0; i < n; i++) {
    const a = ours[i];
    const b = theirs[i];
    if (a === undefined || b === undefined) {
      diffs.push({ index: i, what: a === undefined ? 'frame only node-mavlink found' :
                   'frame node-mavlink did not find', ours: a, theirs: b });
      continue;
    }
    const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
    for (const k of keys) {
      if (k === 'fields' && a.fields && b.fields) {
        const fk = new Set([...Object.keys(a.fields), ...Object.keys(b.fields)]);
        for (const f of fk) {
          if (!sameValue(a.fields[f], b.fields[f])) {
            diffs.push({ index: i, what: `${a.name}.${f}`, ours: a.fields[f], theirs: b.fields[f] });
          }
        }
      } else if (!sameValue(a[k], b[k])) {
        diffs.push({ index: i, what: k, ours: a[k], theirs: b[k] });
      }
    }
  }
  return diffs;
}

// Frames that differ (a frame with several differing fields counts once).
function disagreements(diffs) {
  return new Set(diffs.map((d) => d.index)).size;
}

function describeDiffs(diffs, limit = 10) {
  return diffs.slice(0, limit).map((d) =>
    `  frame ${d.index}: ${d.what}: ours ${JSON.stringify(d.ours)}, node-mavlink ${JSON.stringify(d.theirs)}`)
    .join('\n');
}

// The comparison must bite: one field changed in a copy of `ours` is one
// disagreement, and a frame left out is a difference too. Throws if not.
function checkTheCheckBites(ours) {
  if (ours.length < 2) return;
  const copy = JSON.parse(JSON.stringify(ours));
  const i = Math.floor(copy.length / 2);
  copy[i].crc ^= 1;
  if (disagreements(compareRecords(ours, copy)) !== 1) {
    throw new Error('the comparison missed a changed CRC');
  }
  if (compareRecords(ours, ours.slice(1)).length === 0) {
    throw new Error('the comparison missed a missing frame');
  }
}

function countBy(records, key) {
  const out = {};
  for (const r of records) out[r[key]] = (out[r[key]] || 0) + 1;
  return out;
}

module.exports = {
  mav,
  REGISTRY,
  f32Bits,
  packetRecord,
  LiveDecoder,
  decodeTlog,
  parseDump,
  compareRecords,
  disagreements,
  describeDiffs,
  checkTheCheckBites,
  countBy,
};
