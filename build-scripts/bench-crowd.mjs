// bench-crowd.mjs: the app with a crowd, in Debian's Chromium (headless, software rendering): the
// drawings a second while a 5000-dancer piece plays (counted over two seconds from the fourth frame of
// playback), and the main thread's long tasks while a drone of the 1000-drone example is dragged
// (PerformanceObserver 'longtask', from the press to the drawn steadied result). Three runs each.
//
//   node build-scripts/bench-crowd.mjs          (needs build-scripts/build-wasm.sh first)
import { dragDrone, measurePlayback, openBlock5000 } from '../tests/web/crowds.mjs';
import { launch, openApp } from '../tests/web/harness.mjs';

const session = await launch();
try {
  for (let run = 1; run <= 3; ++run) {
    const { page, context } = await openApp(session);
    await openBlock5000(page);
    const { drawings, seconds } = await measurePlayback(page);
    await context.close();
    const drag = await openApp(session);
    const { longTasks } = await dragDrone(drag.page);
    await drag.context.close();
    console.log(JSON.stringify({ run, playbackDrawingsPerSecond: seconds > 0 ? Number((drawings / seconds).toFixed(1)) : null, dragLongTasks: longTasks.length, dragLongestTaskMs: Math.round(Math.max(0, ...longTasks)) }));
  }
} finally {
  await session.close();
}
