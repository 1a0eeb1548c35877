"""measure: encodings and methods in, timings and errors out (bench), and the value regimes where each fails (stability)."""
