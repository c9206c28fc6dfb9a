// Assembles build/web/index.html from web/index.html: inlines uPlot (from the npm install of
// scripts/build-web.sh), the page's CSS and script, and the shipped scenarios, so that the page
// is one file beside flexarm.js and needs nothing else. A shipped scenario is every
// scenarios/*.yaml with a top-level `arm:` that runs as it is (each is run once here); the ones
// the studies complete with overrides (e.g. no duration) are left out, each named.
//   node web/build-page.mjs ROOT UPLOT_DIST OUTPUT_DIR   (OUTPUT_DIR/flexarm.js already built)
import {readFileSync, readdirSync, writeFileSync, mkdirSync} from 'node:fs';
import {createRequire} from 'node:module';
import {join, resolve} from 'node:path';

const [root, uplotDist, output] = process.argv.slice(2);
if (!root || !uplotDist || !output) {
  console.error('usage: node web/build-page.mjs ROOT UPLOT_DIST OUTPUT_DIR');
  process.exit(2);
}
const read = (path) => readFileSync(path, 'utf8');

const scenarios = readdirSync(join(root, 'scenarios'))
  .filter((name) => name.endsWith('.yaml'))
  .sort()
  .map((name) => ({name, text: read(join(root, 'scenarios', name))}))
  .filter((scenario) => /^arm:/m.test(scenario.text));
const flexarm = createRequire(import.meta.url)(resolve(output, 'flexarm.js'));
await flexarm.ready;
const runnable = scenarios.filter((scenario) => {
  try {
    flexarm.run(scenario.text, {source: scenario.name});
    return true;
  } catch (error) {
    console.log(`build-page: ${scenario.name} left out: ${error.message}`);
    return false;
  }
});

// Text inside <script> and <style> must not close its element early.
const inScript = (text) => text.replace(/<\/(script)/gi, '<\\/$1');
const parts = {
  '/*@UPLOT_CSS@*/': read(join(uplotDist, 'uPlot.min.css')),
  '/*@PAGE_CSS@*/': read(join(root, 'web', 'page.css')),
  '/*@SCENARIOS@*/': inScript(JSON.stringify(runnable)),
  '/*@UPLOT_JS@*/': inScript(read(join(uplotDist, 'uPlot.iife.min.js'))),
  '/*@PAGE_JS@*/': inScript(read(join(root, 'web', 'page.js'))),
};
let page = read(join(root, 'web', 'index.html'));
for (const [marker, text] of Object.entries(parts)) {
  if (!page.includes(marker)) {
    console.error(`build-page: web/index.html has no ${marker}`);
    process.exit(1);
  }
  // A function, so that "$&" and the like in the text are not replacement patterns.
  page = page.replace(marker, () => text);
}
mkdirSync(output, {recursive: true});
writeFileSync(join(output, 'index.html'), page);
console.log(`build-page: ${join(output, 'index.html')} (${page.length} bytes, ${runnable.length} scenarios)`);
