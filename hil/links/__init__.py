"""Link codecs and transports: SocketCAN (cantools over the .dbc) and MAVLink 2 over UDP."""
