# The Bullet backend plugins (C++); skipped where libbullet-dev is not installed.
