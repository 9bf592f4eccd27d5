# The quartic-report command.
