import { launch, openApp, loadExample, settle } from './harness.mjs';
const s = await launch();
const { page, problems } = await openApp(s, {});
await page.evaluate(() => { window.longTasks = []; new PerformanceObserver((l) => window.longTasks.push(...l.getEntries().map((e) => [Math.round(e.startTime), Math.round(e.duration)]))).observe({ type: 'longtask' }); });
const cdp = await page.context().newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
await cdp.send('Profiler.start');
const t0 = await page.evaluate(() => performance.now());
await loadExample(page, 'drone-show');
await settle(page);
const { profile } = await cdp.send('Profiler.stop');
console.log(t0, await page.evaluate(() => window.longTasks));
console.log(await page.evaluate(() => window.sambaApp.stats().drawSamples.slice(-10).map(Math.round)));
// self time per function
const self = new Map();
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const dt = profile.timeDeltas; const samples = profile.samples;
for (let i = 0; i < samples.length; ++i) { const n = byId.get(samples[i]); const k = `${n.callFrame.functionName}@${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; self.set(k, (self.get(k) ?? 0) + dt[i] / 1000); }
console.log([...self.entries()].sort((a, b) => b[1] - a[1]).slice(0, 25).map(([k, v]) => `${v.toFixed(1)} ${k}`).join('\n'));
await s.close();
