#!/bin/sh
# tests/no_device_outputs.sh: no test, bench or script of the project names a
# device as the output path of one of our writers.
#
# Our writers (micc -l/-o, saveMoves/1, world(svg(File)) and "draw the
# world in FILE", the Editor's save, script(1)'s typescript) replace their
# output by rename; pointed at /dev/null as root they replace the device
# with a file.  Shell redirections (>/dev/null) are
# fine: the shell opens the device, nothing renames over it.  The patterns
# are those of a writer's output argument followed by a /dev/ path.
cd "$(dirname "$0")/.." || exit 1
hits=$(grep -rnE --exclude-dir=fuzz -- "(-[lo]|--list|--output|--log|saveMoves\(|svg\(|save|draw .* in|script -q[a-z]* .*\") *['\"]?/dev/" \
        tests Makefile .ci calc/Makefile calc/*.mk micc/Makefile rvg-c/Makefile 2>/dev/null \
        | grep -v '^tests/no_device_outputs.sh:')
if [ -n "$hits" ]; then
    echo "FAIL: a writer is pointed at a device:"; echo "$hits"
    echo "0 passed, 1 failed"; exit 1
fi
echo "no writer pointed at a device: 1 passed, 0 failed"
