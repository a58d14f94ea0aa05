"""Prints a campaign database one line per row, leaving out the wall times and the runs table,
so that two campaigns that ran the same missions print the same lines.

Usage: campaign_dump.py CAMPAIGN.sqlite
"""
import sqlite3
import sys

db = sqlite3.connect(sys.argv[1])
for table, order in (("configuration", "position"), ("missions", "mission"),
                     ("exploration_steps", "mission, step")):
    columns = [row[1] for row in db.execute(f"PRAGMA table_info({table})")
               if not row[1].endswith("wall_seconds")]
    for row in db.execute(f"SELECT {', '.join(columns)} FROM {table} ORDER BY {order}"):
        print(table, repr(row))
