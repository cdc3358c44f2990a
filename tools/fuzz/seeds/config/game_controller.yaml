# game_controller
network:
  group: 224.5.23.1
  port: 10003
  interface: "127.0.0.1"
