# Sourced by the tests that need a tool from outside the project (npm
# packages, chromium): `missing "WHAT"` ends the test as a skip (exit 77,
# ctest SKIP_RETURN_CODE) with a message — or, under CI=true (or
# MORPH_REQUIRE_NPM=1), as a failure, since CI installs every tool.
missing() {
  if [ "${CI:-}" = true ] || [ "${MORPH_REQUIRE_NPM:-}" = 1 ]; then
    echo "FAIL: $1 (required under CI)"
    exit 1
  fi
  echo "SKIP: $1"
  exit 77
}
