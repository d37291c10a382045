output:
  destination: "127.0.0.1:9870"
  format: json
