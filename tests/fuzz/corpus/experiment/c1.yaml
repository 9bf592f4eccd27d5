kind: "unknown "
