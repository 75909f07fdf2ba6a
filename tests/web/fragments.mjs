// SPDX-License-Identifier: MIT
// fragments.mjs: share-link fragments made in Node the way the page makes them (deflate-raw, then
// base64url without padding), for the tests to open, and read back.
import { deflateRawSync, inflateRawSync } from 'node:zlib';

export function fragmentOf(text) {
  return '#c=' + deflateRawSync(Buffer.from(text, 'utf8')).toString('base64url');
}

// The JSON text a share-link fragment carries.
export function textOfFragment(fragment) {
  return inflateRawSync(Buffer.from(fragment.slice('#c='.length), 'base64url')).toString('utf8');
}
