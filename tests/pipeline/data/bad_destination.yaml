output:
  destination: "127.0.0.1"
