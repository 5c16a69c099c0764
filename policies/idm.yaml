kind: idm
description: Keeps its lane, follows the leader with IDM, stops at red lights and stop signs, never changes lane or yields.
