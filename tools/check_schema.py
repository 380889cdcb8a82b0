#!/usr/bin/python3
"""Validates JSON files against docs/netlist.schema.json (a second, independent
reader of the format: the JSON Schema that editors use must accept every
shipped netlist and include file). Usage: check_schema.py SCHEMA FILE..."""
import json
import sys

import jsonschema


def main() -> int:
    schema = json.load(open(sys.argv[1]))
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    failed = 0
    for path in sys.argv[2:]:
        errors = list(validator.iter_errors(json.load(open(path))))
        for e in errors:
            print(f"{path}: /{'/'.join(str(p) for p in e.absolute_path)}: {e.message}")
        failed += bool(errors)
    print(f"{len(sys.argv) - 2 - failed} of {len(sys.argv) - 2} files valid")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
