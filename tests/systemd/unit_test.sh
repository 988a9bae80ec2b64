#!/usr/bin/env bash
# Installs jointd into a scratch DESTDIR and checks what systemd will see: the unit, sysusers and
# tmpfiles snippets land where systemd looks, the unit passes `systemd-analyze verify` (pointed
# at the installed binaries), and its ExecStartPre really runs `jointd --check-config` on a
# shipped robot file. Exit 77 (skipped) without systemd-analyze.
set -euo pipefail
build=$1
command -v systemd-analyze >/dev/null || { echo "SKIPPED: no systemd-analyze"; exit 77; }
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
DESTDIR="$dest" cmake --install "$build" --prefix /usr >/dev/null
for f in usr/bin/jointd usr/bin/jointctl usr/lib/systemd/system/jointd.service \
         usr/lib/sysusers.d/jointd.conf usr/lib/tmpfiles.d/jointd.conf \
         usr/share/jointd/robots/puma560.yaml; do
  [ -e "$dest/$f" ] || { echo "not installed: /$f"; exit 1; }
done
unit="$dest/jointd.service"
sed -e "s#/usr/bin/jointd#$dest/usr/bin/jointd#g" \
    -e "s#/etc/jointd/robot.yaml#$dest/usr/share/jointd/robots/puma560.yaml#g" \
    "$dest/usr/lib/systemd/system/jointd.service" > "$unit"
out=$(systemd-analyze verify "$unit" 2>&1 | grep -v -e "Failed to create" -e "sysinit.target" \
      -e "Unit .* not found" -e "Documentation" || true)
if [ -n "$out" ]; then echo "systemd-analyze verify:"; echo "$out"; exit 1; fi
grep -q '^Type=notify' "$unit" && grep -q '^WatchdogSec=' "$unit" || { echo "unit lost Type=notify/WatchdogSec"; exit 1; }
pre=$(sed -n 's/^ExecStartPre=//p' "$unit")
$pre >/dev/null || { echo "ExecStartPre failed: $pre"; exit 1; }
grep -q '^u jointd ' "$dest/usr/lib/sysusers.d/jointd.conf"
echo "ok: unit, sysusers, tmpfiles installed; verify clean; ExecStartPre passes"
