// fragments.mjs: share-link fragments made in Node the way the page makes them (deflate-raw, then
// base64url without padding), for the tests to open.
import { deflateRawSync } from 'node:zlib';

export function fragmentOf(text) {
  return '#c=' + deflateRawSync(Buffer.from(text, 'utf8')).toString('base64url');
}
