<?xml version="1.0" encoding="UTF-8"?>
<!-- No background demand: for scenarios whose only traffic is the ego and the
     scripted jaywalkers (SUMO needs no route file, but this names the intent). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
</routes>
