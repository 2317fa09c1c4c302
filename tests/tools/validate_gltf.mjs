#!/usr/bin/env node
// Validate glTF 2.0 files (.glb or .gltf) with the Khronos glTF validator
// (npm package `gltf-validator`) and print one JSON array of reports on stdout,
// one report per file in argument order.
//
// Usage: node tests/tools/validate_gltf.mjs FILE [FILE ...]
//
// Exit status: 0 when every file has zero errors, 1 when some file has errors,
// 2 when the validator cannot be loaded or a file cannot be read.
// Each report is the validator's own object (issues.numErrors,
// issues.numWarnings, issues.messages[...] with code, message, severity,
// pointer), with all issues listed (maxIssues 0) and no timestamp.

import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);

async function main(argv) {
  if (argv.length === 0) {
    process.stderr.write("usage: validate_gltf.mjs FILE [FILE ...]\n");
    return 2;
  }
  let validator;
  try {
    validator = require("gltf-validator");
  } catch (err) {
    process.stderr.write(
      "cannot load the npm package 'gltf-validator' (run `npm install` in the repository root): " +
        String(err && err.message ? err.message : err) + "\n",
    );
    return 2;
  }
  const reports = [];
  let status = 0;
  for (const file of argv) {
    let bytes;
    try {
      bytes = new Uint8Array(fs.readFileSync(file));
    } catch (err) {
      process.stderr.write(`${file}: cannot read: ${err.message}\n`);
      return 2;
    }
    const dir = path.dirname(path.resolve(file));
    let report;
    try {
      report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        writeTimestamp: false,
        externalResourceFunction: (uri) =>
          new Promise((resolve, reject) => {
            fs.readFile(path.resolve(dir, decodeURIComponent(uri)), (err, data) =>
              err ? reject(err.toString()) : resolve(new Uint8Array(data)),
            );
          }),
      });
    } catch (err) {
      // The validator rejects when it cannot even detect the format.
      report = {
        uri: path.basename(file),
        validatorVersion: validator.version(),
        issues: {
          numErrors: 1,
          numWarnings: 0,
          numInfos: 0,
          numHints: 0,
          messages: [{ code: "VALIDATOR_REJECTED", message: String(err), severity: 0 }],
          truncated: false,
        },
      };
    }
    if (report.issues.numErrors > 0) status = 1;
    reports.push(report);
  }
  process.stdout.write(JSON.stringify(reports, null, 1) + "\n");
  return status;
}

main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (err) => {
    process.stderr.write(`validate_gltf.mjs: ${err && err.stack ? err.stack : err}\n`);
    process.exit(2);
  },
);
