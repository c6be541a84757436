# The Qt window arrives with the window issue.
