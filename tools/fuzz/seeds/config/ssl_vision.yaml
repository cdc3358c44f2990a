# ssl_vision
network:
  group: 224.5.23.2
  port: 10006
  interface: ""
max_packets_per_poll: 512
