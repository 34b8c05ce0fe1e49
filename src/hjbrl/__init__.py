"""hjbrl: continuous-time reinforcement learning (Doya 2000)."""

__version__ = "0.1.0"
