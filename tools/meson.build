# tools/: what is built on the runtime but is not part of it -- the steering
# scenarios and their metrics (a library the benchmarks and tests share), and
# the `adapt` command: host, console, benchmarks.
subdir('steer')
subdir('measure')
subdir('adapt')
