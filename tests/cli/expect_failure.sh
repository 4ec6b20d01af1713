#!/usr/bin/env bash
# expect_failure.sh REGEX COMMAND...: passes when COMMAND exits with a clean error status (1..3, never a
# signal or crash) and its stderr matches REGEX (extended grep).
set -u
regex=$1
shift
stderr=$("$@" 2>&1 >/dev/null)
status=$?
if [ "$status" -eq 0 ] || [ "$status" -gt 3 ]; then
  echo "expected exit status 1..3, got $status from: $*"
  echo "$stderr"
  exit 1
fi
if ! grep -Eq -- "$regex" <<<"$stderr"; then
  echo "stderr does not match /$regex/:"
  echo "$stderr"
  exit 1
fi
echo "ok: exit $status, stderr matches /$regex/"
