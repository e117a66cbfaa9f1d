"""The avoidance decision, one object shared by fast time and the service:
threat selection (``threats``), the FIS's vertical escape (``escape``), the
resolution's state (``state``), and ``avoidance.Avoidance`` that runs them."""
