// Generates the TypeScript flatbuffers code from ../schema/*.fbs into src/generated/
// (never committed) with Debian's flatc. Run by `npm run build` before vite.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const schemaDir = resolve(here, '../../schema');
const outDir = resolve(here, '../src/generated');
const flatc = process.env.FLATC ?? 'flatc';

rmSync(outDir, { recursive: true, force: true });
mkdirSync(outDir, { recursive: true });
const schemas = readdirSync(schemaDir).filter((f) => f.endsWith('.fbs')).map((f) => join(schemaDir, f));
try {
  execFileSync(flatc, ['--ts', '--gen-object-api', '-o', outDir, ...schemas], { stdio: 'inherit' });
} catch (err) {
  console.error(`gen-schema: ${flatc} failed on ${schemas.join(' ')}: ${err.message}`);
  process.exit(1);
}
// The generated files import names they do not use: keep the app's strict unused checks for
// our code and switch type diagnostics off for generated code only.
const walk = (dir) => readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(dir, e.name)) : [join(dir, e.name)]));
for (const file of walk(outDir).filter((f) => f.endsWith('.ts'))) writeFileSync(file, `// @ts-nocheck\n${readFileSync(file, 'utf8')}`);
console.log(`gen-schema: ${schemas.length} schema(s) -> ${outDir}`);
