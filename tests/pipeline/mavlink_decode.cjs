#!/usr/bin/env node
// Independent MAVLink decoder for pipeline_test: reads a file of concatenated MAVLink frames and
// prints one JSON line per valid packet (node-mavlink from the npm registry), then a summary
// line {"invalid": N}. Usage: NODE_PATH=.../node_modules node mavlink_decode.cjs FRAMES.bin
'use strict';
const fs = require('node:fs');
const { Readable } = require('node:stream');
const { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } = require('node-mavlink');

const registry = { ...minimal.REGISTRY, ...common.REGISTRY };
const splitter = new MavLinkPacketSplitter();
const input = Readable.from([fs.readFileSync(process.argv[2])]);
const parser = input.pipe(splitter).pipe(new MavLinkPacketParser());

const plain = (v) => {
  if (typeof v === 'bigint') return v.toString();
  if (typeof v === 'number' && Number.isNaN(v)) return 'NaN';
  if (Array.isArray(v)) return v.map(plain);
  return v;
};

parser.on('data', (packet) => {
  const clazz = registry[packet.header.msgid];
  const out = {
    msgid: packet.header.msgid,
    seq: packet.header.seq,
    sysid: packet.header.sysid,
    compid: packet.header.compid,
    len: packet.header.payloadLength,
  };
  if (clazz) {
    const data = packet.protocol.data(packet.payload, clazz);
    for (const f of clazz.FIELDS) out[f.source] = plain(data[f.name]);
  }
  console.log(JSON.stringify(out));
});
parser.on('end', () => console.log(JSON.stringify({ invalid: splitter.invalidPackages })));
