"""vbp-asp: view-based planning on answer set programming."""
